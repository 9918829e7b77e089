//! Writes the FMU's `modelDescription.xml` and `documentation/index.html` into the folder given as
//! the only argument (`cargo xtask fmu` runs it, then zips the folder with the shared library).

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(dir) = std::env::args_os().nth(1).map(PathBuf::from) else {
        eprintln!("usage: model-description <output folder>");
        return ExitCode::from(2);
    };
    let xml = match fmu::model_description_xml() {
        Ok(x) => x,
        Err(e) => {
            eprintln!("model-description: {e}");
            return ExitCode::FAILURE;
        }
    };
    let docs = dir.join("documentation");
    let written = std::fs::create_dir_all(&docs)
        .and_then(|()| std::fs::write(dir.join("modelDescription.xml"), xml))
        .and_then(|()| std::fs::write(docs.join("index.html"), fmu::doc::documentation_html()));
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("model-description: writing into {}: {e}", dir.display());
            ExitCode::FAILURE
        }
    }
}
