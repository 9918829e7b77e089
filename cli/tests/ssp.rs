//! `stagesim ssp` on bad input: each case fails with a message that says what is wrong and what
//! to do. (The archive itself is run in libcosim and fmpy by cosim-tests/test_system.py, which
//! has the packaged FMU.)

use std::process::Command;

fn ssp(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn bad_invocations_say_what_is_needed() {
    let dir = std::env::temp_dir().join(format!("stagesim-ssp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (ok, err) = ssp(&["ssp"]);
    assert!(!ok && err.contains("--out DIR"), "{err}");

    let missing = dir.join("none.fmu");
    let out = dir.to_str().unwrap();
    let (ok, err) = ssp(&["--out", out, "ssp", "--fmu", missing.to_str().unwrap()]);
    assert!(!ok && err.contains("cargo xtask fmu") && err.contains("none.fmu"), "{err}");

    let not_zip = dir.join("text.fmu");
    std::fs::write(&not_zip, "not an archive").unwrap();
    let (ok, err) = ssp(&["--out", out, "ssp", "--fmu", not_zip.to_str().unwrap()]);
    assert!(!ok && err.contains("is not an FMU"), "{err}");

    // An FMU of another build (a GUID this binary's table does not give).
    let foreign = dir.join("foreign.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&foreign).unwrap());
    zip.start_file("modelDescription.xml", zip::write::SimpleFileOptions::default()).unwrap();
    std::io::Write::write_all(&mut zip, b"<fmiModelDescription guid=\"{0}\"/>").unwrap();
    zip.finish().unwrap();
    let (ok, err) = ssp(&["--out", out, "ssp", "--fmu", foreign.to_str().unwrap()]);
    assert!(!ok && err.contains("not the FMU of this stagesim build"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
