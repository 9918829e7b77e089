//! Messages to the importer through its `fmi2CallbackLogger` (FMI 2.0 section 2.1.5).
//!
//! Every message goes out with the importer's `componentEnvironment`, the instance name and a
//! non-NULL category from [`Category`]. The logger is printf-style, so every `%` of the message is
//! doubled and NUL bytes are dropped: a message with a `%` in it can neither crash a formatting
//! logger nor read arguments that were never passed.

use crate::ffi::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::CString;

/// The log categories this FMU declares in modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Calls that returned fmi2Error: misuse, bad values, wrong state.
    Error,
    /// Calls that returned fmi2Warning.
    Warning,
    /// Staging events and state-machine transitions (only with debug logging on).
    Events,
    /// Every FMI call: only when the importer names `logCalls` in fmi2SetDebugLogging.
    Calls,
}

impl Category {
    /// All categories, in declaration order.
    pub const ALL: [Category; 4] =
        [Category::Error, Category::Warning, Category::Events, Category::Calls];

    /// The category's name as declared in `<LogCategories>`.
    pub fn name(self) -> &'static str {
        match self {
            Category::Error => "logStatusError",
            Category::Warning => "logStatusWarning",
            Category::Events => "logEvents",
            Category::Calls => "logCalls",
        }
    }

    /// What the category holds, for modelDescription.xml.
    pub fn description(self) -> &'static str {
        match self {
            Category::Error => {
                "Calls that return fmi2Error, with the variable, value and accepted range"
            }
            Category::Warning => "Calls that return fmi2Warning",
            Category::Events => "Staging events and state-machine transitions",
            Category::Calls => "Every FMI function call",
        }
    }

    /// The category named `name`, if it is one of ours.
    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// Always on: errors and warnings.
const ALWAYS: u8 = 1 << (Category::Error as u8) | 1 << (Category::Warning as u8);
/// What "debug logging on" means without named categories (`loggingOn` of fmi2Instantiate, or
/// fmi2SetDebugLogging with nCategories = 0): staging events besides errors and warnings. Call
/// tracing (`logCalls`, a message per FMI call) floods an importer's log and slows every call, so
/// it is on only when the importer asks for it by name.
const DEFAULT_DEBUG: u8 = ALWAYS | 1 << (Category::Events as u8);

/// The importer's logger with its environment and the instance name, plus which categories are on.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance: CString,
    /// Bit set of enabled categories (bit = `1 << category`).
    enabled: u8,
}

impl Logger {
    /// A logger calling `callback` (may be `None`: then nothing is logged). Errors and warnings are
    /// always on; the debug categories start off (`fmi2SetDebugLogging` turns them on).
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance: &str,
    ) -> Logger {
        Logger { callback, env, instance: c_string(instance), enabled: ALWAYS }
    }

    /// The instance name as given to `fmi2Instantiate`.
    pub fn instance_name(&self) -> String {
        self.instance.to_string_lossy().into_owned()
    }

    /// Turns debug logging on (`on`) or off for `categories`. With none named, on means the
    /// default set (errors, warnings, events; `logCalls` only by name) and off means errors and
    /// warnings only. Errors and warnings stay on unless named explicitly. Returns the first
    /// unknown category name, if any (then nothing changes).
    pub fn set_debug(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let mut bits = 0u8;
        if categories.is_empty() {
            bits = DEFAULT_DEBUG;
        } else {
            for name in categories {
                match Category::from_name(name) {
                    Some(c) => bits |= c.bit(),
                    None => return Err(name.clone()),
                }
            }
        }
        if on {
            self.enabled |= bits;
        } else if categories.is_empty() {
            self.enabled = ALWAYS;
        } else {
            self.enabled &= !bits;
        }
        Ok(())
    }

    /// Whether `category` is currently enabled.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled & category.bit() != 0
    }

    /// Sends `message` with `status` under `category`, if the category is on and a logger exists.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        if !self.enabled(category) {
            return;
        }
        let category = c_string(category.name());
        let text = c_string(&message.replace('%', "%%"));
        // SAFETY: the importer gave us this callback for exactly these arguments; every string is a
        // valid NUL-terminated C string that outlives the call, and the format has no conversion
        // specification left (every `%` is doubled), so no variadic argument is read.
        unsafe {
            callback(self.env, self.instance.as_ptr(), status, category.as_ptr(), text.as_ptr())
        };
    }

    /// Logs an error (category `logStatusError`).
    pub fn error(&self, message: &str) {
        self.log(fmi2Status::fmi2Error, Category::Error, message);
    }
}

/// `text` as a C string, NUL bytes dropped.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "")).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn category_names_round_trip() {
        for c in Category::ALL {
            assert_eq!(Category::from_name(c.name()), Some(c));
        }
        assert_eq!(Category::from_name("nonsense"), None);
    }

    #[test]
    fn debug_switches_only_named_categories() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x");
        assert!(l.enabled(Category::Error) && !l.enabled(Category::Calls));
        l.set_debug(true, &["logCalls".into()]).unwrap();
        assert!(l.enabled(Category::Calls) && !l.enabled(Category::Events));
        l.set_debug(true, &[]).unwrap();
        assert!(l.enabled(Category::Events));
        l.set_debug(false, &[]).unwrap();
        assert!(!l.enabled(Category::Calls), "off for all categories switches logCalls off too");
        assert!(l.enabled(Category::Error) && !l.enabled(Category::Events));
        assert_eq!(l.set_debug(true, &["bogus".into()]), Err("bogus".into()));
    }

    /// Issue 15 item 8: debug logging without named categories (fmi2Instantiate's loggingOn, or
    /// fmi2SetDebugLogging(true) with none) gives events, errors and warnings, not a message per
    /// call; `logCalls` comes on only when named.
    #[test]
    fn call_tracing_only_when_named() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x");
        l.set_debug(true, &[]).unwrap();
        assert!(l.enabled(Category::Events) && l.enabled(Category::Error));
        assert!(l.enabled(Category::Warning));
        assert!(!l.enabled(Category::Calls), "logCalls on without being asked for");
        l.set_debug(true, &["logCalls".into()]).unwrap();
        assert!(l.enabled(Category::Calls));
    }
}
