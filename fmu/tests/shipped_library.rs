//! The shared library inside the packaged FMU, as integration engineers receive it (issue 15
//! items 2-4): it must load on any x86_64 Linux with glibc 2.17 or newer (manylinux2014), carry
//! no RPATH/RUNPATH (the build machine's target/mujoco/lib once leaked in), be stripped, and hold
//! no path of the build machine. Read with `object` from the archive `cargo xtask fmu` writes.

mod support;

use object::elf;
use object::read::elf::{Dyn, FileHeader, SectionHeader};
use std::io::Read;

/// `binaries/linux64/StagedPropulsion.so` out of the packaged FMU.
fn shipped_library() -> Vec<u8> {
    let path = support::packaged_fmu();
    let file = std::fs::File::open(&path).expect("opening the .fmu");
    let mut zip = zip::ZipArchive::new(file).expect("the .fmu is a zip archive");
    let mut so = zip
        .by_name(&format!("binaries/linux64/{}.so", fmu::xml::MODEL_IDENTIFIER))
        .expect("the .fmu holds binaries/linux64/StagedPropulsion.so");
    let mut data = Vec::new();
    so.read_to_end(&mut data).expect("reading the library");
    data
}

/// `(major, minor)` of a `GLIBC_x.y` version name.
fn glibc_version(name: &str) -> Option<(u32, u32)> {
    let v = name.strip_prefix("GLIBC_")?;
    let mut parts = v.split('.').map(|p| p.parse::<u32>().ok());
    Some((parts.next()??, parts.next().flatten().unwrap_or(0)))
}

#[test]
fn shipped_library_loads_on_glibc_2_17_and_has_no_rpath_or_build_paths() {
    let data = shipped_library();
    let header = elf::FileHeader64::<object::Endianness>::parse(&*data).expect("an ELF64 file");
    let endian = header.endian().expect("endianness");
    let sections = header.sections(endian, &*data).expect("section table");

    // No RPATH / RUNPATH entry in the dynamic section.
    let (dynamic, _) =
        sections.dynamic(endian, &*data).expect("dynamic section").expect("a dynamic library");
    for d in dynamic {
        let tag = d.tag32(endian);
        assert!(
            tag != Some(elf::DT_RPATH) && tag != Some(elf::DT_RUNPATH),
            "the shipped library has an RPATH/RUNPATH entry (tag {tag:?})"
        );
    }

    // Every glibc symbol version it needs is <= 2.17.
    let (mut needs, link) =
        sections.gnu_verneed(endian, &*data).expect("verneed").expect("version needs");
    let strings = sections.strings(endian, &*data, link).expect("verneed strings");
    let mut versions = Vec::new();
    while let Some((_, mut aux)) = needs.next().expect("verneed entry") {
        while let Some(a) = aux.next().expect("vernaux entry") {
            let name = String::from_utf8_lossy(a.name(endian, strings).expect("version name"));
            if let Some(v) = glibc_version(&name) {
                versions.push((v, name.into_owned()));
            }
        }
    }
    versions.sort();
    let (newest, name) = versions.last().cloned().expect("the library needs glibc versions");
    assert!(newest <= (2, 17), "needs {name}: does not load on glibc 2.17 (all: {versions:?})");

    // Stripped: no static symbol table (the exported fmi2* functions are in .dynsym).
    assert!(
        !sections.iter().any(|s| s.sh_type(endian) == elf::SHT_SYMTAB),
        "the shipped library is not stripped"
    );
    assert!(contains(&data, b"fmi2DoStep"), "fmi2DoStep is not exported");

    // No path of the build machine: the workspace and cargo's home (registry sources); panic
    // locations name them relative (`stagesim/...`, `cargo/registry/...`).
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root");
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(std::path::PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| std::path::Path::new(&h).join(".cargo")))
        .expect("CARGO_HOME or HOME");
    for dir in [root, cargo_home.as_path()] {
        let dir = format!("{}/", dir.display());
        assert!(!contains(&data, dir.as_bytes()), "the library holds the build path {dir}");
    }
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}
