//! The C types of the FMI 2.0 standard (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), written out
//! as Rust declarations with the same layout, so the exported functions have the standard signatures.

#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque instance handle handed to the importer (`fmi2Component`).
pub type fmi2Component = *mut c_void;
/// Importer's opaque pointer passed back to its callbacks (`fmi2ComponentEnvironment`).
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque saved FMU state (`fmi2FMUstate`).
pub type fmi2FMUstate = *mut c_void;
/// Value reference of a variable (`fmi2ValueReference`).
pub type fmi2ValueReference = c_uint;
/// Real value (`fmi2Real`).
pub type fmi2Real = f64;
/// Integer and enumeration value (`fmi2Integer`).
pub type fmi2Integer = c_int;
/// Boolean as an int: `fmi2True` = 1, `fmi2False` = 0 (`fmi2Boolean`).
pub type fmi2Boolean = c_int;
/// Character of a string (`fmi2Char`).
pub type fmi2Char = c_char;
/// Zero-terminated string (`fmi2String`).
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized state (`fmi2Byte`).
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// Return status of every FMI function (`fmi2Status`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Things are not quite right, but the computation can continue.
    fmi2Warning = 1,
    /// The step was not done (co-simulation).
    fmi2Discard = 2,
    /// The instance cannot continue; reset, restore a state or free it.
    fmi2Error = 3,
    /// The instance is irreparably broken.
    fmi2Fatal = 4,
    /// An asynchronous step is still running.
    fmi2Pending = 5,
}

/// The kind of FMU (`fmi2Type`), argument of `fmi2Instantiate`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Type {
    /// Model Exchange.
    fmi2ModelExchange = 0,
    /// Co-Simulation.
    fmi2CoSimulation = 1,
}

/// Which status a `fmi2Get*Status` call asks for (`fmi2StatusKind`), as a plain int so that an
/// out-of-range value from the importer is not undefined behaviour.
pub type fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// The standard's name of a status kind (`fmi2DoStepStatus` ...), or a description of an
/// out-of-range value, for the messages of the `fmi2Get*Status` functions.
pub fn status_kind_name(kind: fmi2StatusKind) -> String {
    match kind {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus".into(),
        FMI2_PENDING_STATUS => "fmi2PendingStatus".into(),
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".into(),
        FMI2_TERMINATED => "fmi2Terminated".into(),
        other => format!("{other} (not an fmi2StatusKind)"),
    }
}

/// The importer's printf-style logger (`fmi2CallbackLogger`): environment, instance name, status,
/// category, message format, then the format's arguments.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `calloc`-like allocator (`fmi2CallbackAllocateMemory`); unused (canNotUseMemoryManagementFunctions).
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `free`-like deallocator (`fmi2CallbackFreeMemory`); unused.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// Asynchronous step completion (`fmi2StepFinished`); unused (no asynchronous steps).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// The callbacks handed to `fmi2Instantiate` (`fmi2CallbackFunctions`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// Logger; may be NULL, then nothing is logged.
    pub logger: fmi2CallbackLogger,
    /// Allocator (not used by this FMU).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Deallocator (not used by this FMU).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step callback (not used).
    pub stepFinished: fmi2StepFinished,
    /// Passed back as the first argument of every callback.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
