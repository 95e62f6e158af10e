//! `cargo xtask dist`: the distributable FMUs. Both libraries cross-built with zig
//! (cargo-zigbuild) for five platforms in the `dist` profile, stripped, and packaged into
//! target/fmu-dist/ for FMI 3 and FMI 2 with the SSP files around them. `cargo xtask fmu` stays
//! native-only.
//!
//! The tools install on first use: zig and cargo-zigbuild from PyPI (`ziglang`,
//! `cargo-zigbuild`) into a virtual environment outside the repository, the Rust targets with
//! rustup. The
//! macOS libraries are linked by rust-lld, which rustc ships (see [`Tools::build`]).

use crate::fmu::{self, Platform, Standard};
use crate::{root, ssp, suite};
use object::read::NameOrOrdinal;
use object::{Architecture, BinaryFormat, Object};
use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One platform of the distributable FMUs.
pub struct Target {
    /// Rust's target triple.
    pub triple: &'static str,
    /// What cargo-zigbuild builds: the triple, for Linux with the oldest glibc it links against.
    zig_target: &'static str,
    pub platform: Platform,
    /// The object format and architecture of its library.
    pub format: BinaryFormat,
    pub architecture: Architecture,
    /// The macOS version the library is built for (MACOSX_DEPLOYMENT_TARGET), else None.
    macos: Option<&'static str>,
}

/// FMI 3 platform tuples; FMI 2 names where FMI 2.0 has them (win64, linux64, darwin64).
/// FMI 2.0.4 (section 2.3) names no other platform and says that the FMI 3.0 platform tuples
/// should be used for any other: aarch64-linux and aarch64-darwin in both standards.
pub const TARGETS: [Target; 5] = [
    Target {
        triple: "x86_64-unknown-linux-gnu",
        zig_target: "x86_64-unknown-linux-gnu.2.17",
        platform: fmu::NATIVE,
        format: BinaryFormat::Elf,
        architecture: Architecture::X86_64,
        macos: None,
    },
    Target {
        triple: "aarch64-unknown-linux-gnu",
        zig_target: "aarch64-unknown-linux-gnu.2.17",
        platform: Platform {
            fmi3: "aarch64-linux",
            fmi2: "aarch64-linux",
        },
        format: BinaryFormat::Elf,
        architecture: Architecture::Aarch64,
        macos: None,
    },
    Target {
        triple: "x86_64-pc-windows-gnu",
        zig_target: "x86_64-pc-windows-gnu",
        platform: Platform {
            fmi3: "x86_64-windows",
            fmi2: "win64",
        },
        format: BinaryFormat::Pe,
        architecture: Architecture::X86_64,
        macos: None,
    },
    Target {
        triple: "x86_64-apple-darwin",
        zig_target: "x86_64-apple-darwin",
        platform: Platform {
            fmi3: "x86_64-darwin",
            fmi2: "darwin64",
        },
        format: BinaryFormat::MachO,
        architecture: Architecture::X86_64,
        macos: Some("10.12"),
    },
    Target {
        triple: "aarch64-apple-darwin",
        zig_target: "aarch64-apple-darwin",
        platform: Platform {
            fmi3: "aarch64-darwin",
            fmi2: "aarch64-darwin",
        },
        format: BinaryFormat::MachO,
        architecture: Architecture::Aarch64,
        macos: Some("11.0"),
    },
];

impl Target {
    /// The library's file name as the linker writes it, and as the FMU stores it.
    fn file_names(&self, identifier: &str) -> (String, String) {
        match self.format {
            BinaryFormat::Pe => (format!("{identifier}.dll"), format!("{identifier}.dll")),
            BinaryFormat::MachO => (
                format!("lib{identifier}.dylib"),
                format!("{identifier}.dylib"),
            ),
            _ => (format!("lib{identifier}.so"), format!("{identifier}.so")),
        }
    }
}

/// Where the distributable FMUs and SSP files go (not target/dist/, where cargo keeps the
/// `dist` profile's build scripts when it cross-compiles).
pub fn dist_dir() -> PathBuf {
    root().join("target/fmu-dist")
}

/// Builds every platform's libraries, strips them into target/fmu-dist/binaries/, packages the
/// FMUs and the SSP files into target/fmu-dist/ and prints each library's size and exports.
pub fn run() -> Result<(), String> {
    let zig = Tools::install()?;
    for target in &TARGETS {
        zig.build(
            target,
            &[
                "-p",
                "forearm-plant-fmu",
                "-p",
                "forearm-lqr-fmu",
                "-p",
                "forearm-reference-fmu",
            ],
            "dist",
        )?;
    }
    let out_dir = dist_dir();
    for fmu in fmu::forearm_fmus() {
        let identifier = fmu.description.model_identifier;
        let mut libraries = vec![];
        for target in &TARGETS {
            let (built, packaged) = target.file_names(identifier);
            let built = root()
                .join("target")
                .join(target.triple)
                .join("dist")
                .join(built);
            let folder = out_dir.join("binaries").join(target.platform.fmi3);
            fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
            let stripped = folder.join(packaged);
            // Mach-O keeps its external symbols (dyld's export trie refers to them): only the
            // local ones go (llvm-strip -x). llvm-objcopy rewrites the arm64 ad-hoc signature;
            // the dist test checks its page hashes.
            let strip = if target.format == BinaryFormat::MachO {
                "--discard-all"
            } else {
                "--strip-all"
            };
            fmu::objcopy(&[&built, &stripped], &[strip])?;
            report(target, &stripped)?;
            libraries.push((target.platform, stripped));
        }
        for standard in Standard::ALL {
            fmu::package(&fmu, standard, &libraries, &out_dir)?;
        }
    }
    ssp::write_packages(&out_dir)?;
    Ok(())
}

/// Prints what the dist test checks of the library at `path`.
fn report(target: &Target, path: &Path) -> Result<(), String> {
    let data = fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let library = inspect(&data).map_err(|e| format!("{}: {e}", path.display()))?;
    let glibc = library
        .newest_glibc
        .map_or(String::new(), |(major, minor)| {
            format!(", needs GLIBC_{major}.{minor}")
        });
    println!(
        "{}: {} bytes, {:?} {:?}, {} exports{glibc}",
        path.display(),
        data.len(),
        library.format,
        library.architecture,
        library.exports.len(),
    );
    if (library.format, library.architecture) != (target.format, target.architecture) {
        return Err(format!(
            "{}: not a {} library",
            path.display(),
            target.triple
        ));
    }
    if !library.stripped {
        return Err(format!("{}: not stripped", path.display()));
    }
    Ok(())
}

/// What the dist check reads from one library.
pub struct Library {
    pub format: BinaryFormat,
    pub architecture: Architecture,
    /// The exported function names, without Mach-O's leading underscore, sorted.
    pub exports: Vec<String>,
    /// The newest GLIBC_x.y symbol version an ELF library needs.
    pub newest_glibc: Option<(u32, u32)>,
    /// No debug info, and no symbol table beyond the exports (Mach-O keeps its external
    /// symbols, which the exports refer to).
    pub stripped: bool,
}

pub fn inspect(data: &[u8]) -> Result<Library, String> {
    let file = object::File::parse(data).map_err(|e| e.to_string())?;
    let mut exports = vec![];
    for export in file.exports().map_err(|e| e.to_string())? {
        let export = export.map_err(|e| e.to_string())?;
        let name = match export.name() {
            NameOrOrdinal::Name(name) => String::from_utf8_lossy(name).into_owned(),
            NameOrOrdinal::Ordinal(ordinal) => format!("#{ordinal}"),
        };
        exports.push(match file.format() {
            BinaryFormat::MachO => name.strip_prefix('_').unwrap_or(&name).to_owned(),
            _ => name,
        });
    }
    exports.sort();
    let newest_glibc = match &file {
        object::File::Elf64(elf) => newest_glibc(elf)?,
        _ => None,
    };
    let stripped = !file.has_debug_symbols()
        && (file.format() == BinaryFormat::MachO || file.symbols().next().is_none());
    Ok(Library {
        stripped,
        format: file.format(),
        architecture: file.architecture(),
        exports,
        newest_glibc,
    })
}

/// The newest `GLIBC_x.y` among the versions the library needs (`.gnu.version_r`).
fn newest_glibc(elf: &object::read::elf::ElfFile64) -> Result<Option<(u32, u32)>, String> {
    let (endian, data) = (elf.endian(), elf.data());
    let sections = elf.elf_section_table();
    let Some((mut needs, link)) = sections
        .gnu_verneed(endian, data)
        .map_err(|e| e.to_string())?
    else {
        return Ok(None);
    };
    let strings = sections
        .strings(endian, data, link)
        .map_err(|e| e.to_string())?;
    let mut newest = None;
    while let Some((_, mut versions)) = needs.next().map_err(|e| e.to_string())? {
        while let Some(version) = versions.next().map_err(|e| e.to_string())? {
            let name = version.name(endian, strings).map_err(|e| e.to_string())?;
            let name = String::from_utf8_lossy(name);
            let Some(number) = name.strip_prefix("GLIBC_") else {
                continue;
            };
            let mut parts = number.split('.').map(|p| p.parse::<u32>().ok());
            if let (Some(Some(major)), Some(Some(minor))) = (parts.next(), parts.next()) {
                newest = newest.max(Some((major, minor)));
            }
        }
    }
    Ok(newest)
}

/// zig and cargo-zigbuild (both from PyPI, in one virtual environment), installed when
/// missing.
pub struct Tools {
    zig: PathBuf,
    cargo_zigbuild: PathBuf,
}

impl Tools {
    /// Brings up the tools' virtual environment and the Rust targets.
    pub fn install() -> Result<Self, String> {
        let listed = Command::new("rustup")
            .args(["target", "list", "--installed"])
            .output()
            .map_err(|e| format!("rustup target list: {e}"))?;
        let listed = String::from_utf8_lossy(&listed.stdout);
        let missing: Vec<&str> = TARGETS
            .iter()
            .map(|t| t.triple)
            .filter(|t| !listed.lines().any(|line| line == *t))
            .collect();
        if !missing.is_empty() {
            suite::run_command(
                Command::new("rustup")
                    .args(["target", "add"])
                    .args(&missing),
                false,
            )?;
        }
        let venv = tools_dir()?.join("zig-venv");
        let requirements = root().join("xtask/zig-requirements.txt");
        let python = suite::venv(&venv, &requirements, true, false)?.expect("installed when asked");
        let out = Command::new(&python)
            .args([
                "-c",
                "import os, ziglang; print(os.path.dirname(ziglang.__file__))",
            ])
            .output()
            .map_err(|e| format!("{}: {e}", python.display()))?;
        let folder = String::from_utf8_lossy(&out.stdout).trim().to_owned();
        let zig = Path::new(&folder).join("zig");
        if !out.status.success() || !zig.is_file() {
            return Err(format!("no zig in {}'s ziglang package", venv.display()));
        }
        let cargo_zigbuild = venv.join("bin/cargo-zigbuild");
        Ok(Self {
            zig,
            cargo_zigbuild,
        })
    }

    /// `cargo zigbuild --profile <profile> --target <target> <args>`.
    pub fn build(&self, target: &Target, args: &[&str], profile: &str) -> Result<(), String> {
        let mut command = Command::new(&self.cargo_zigbuild);
        command
            .args(["zigbuild", "--quiet", "--profile", profile, "--target"])
            .arg(target.zig_target)
            .args(args)
            .env("CARGO_ZIGBUILD_ZIG_PATH", &self.zig);
        if let Some(version) = target.macos {
            command.env("MACOSX_DEPLOYMENT_TARGET", version);
            self.link_with_lld(target, &mut command)?;
        }
        suite::run_command(&mut command, false)
    }

    /// Links the macOS libraries with LLVM's Mach-O linker (rust-lld, shipped with rustc)
    /// through fmu-build/macos-ld.sh instead of zig's, which ignores export lists. The linker
    /// reads zig's stub of libSystem, with the arm64e targets that rust-lld does not know
    /// (arm64e.x1) dropped and arm64e read as arm64, which the system library also serves.
    fn link_with_lld(&self, target: &Target, command: &mut Command) -> Result<(), String> {
        let stub = self
            .zig
            .parent()
            .expect("zig lives in a folder")
            .join("lib/libc/darwin/libSystem.tbd");
        let text = fs::read_to_string(&stub).map_err(|e| format!("{}: {e}", stub.display()))?;
        let libs = root().join("target/macos-libs");
        fs::create_dir_all(&libs).map_err(|e| format!("{}: {e}", libs.display()))?;
        let text = arm64_stub(&text);
        for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
            let path = libs.join(name);
            fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        let variable = target.triple.to_uppercase().replace('-', "_");
        command
            .env(
                format!("CARGO_TARGET_{variable}_LINKER"),
                root().join("fmu-build/macos-ld.sh"),
            )
            .env(
                format!("CARGO_TARGET_{variable}_RUSTFLAGS"),
                "-C linker-flavor=ld64.lld",
            )
            .env("FOREARM_RUST_LLD", fmu::rust_tool("rust-lld")?)
            .env("FOREARM_MACOS_LIBS", libs);
        Ok(())
    }

    /// `zig <args>` (zig cc, for example).
    pub fn zig(&self) -> Command {
        Command::new(&self.zig)
    }
}

/// A text-based stub of a macOS library (TAPI .tbd) that rust-lld reads for arm64 too: in
/// every `targets: [ … ]` list, arm64e.x1 targets dropped and arm64e ones named arm64.
fn arm64_stub(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(key) = rest.find("targets:") {
        let (Some(open), Some(close)) = (rest[key..].find('['), rest[key..].find(']')) else {
            break;
        };
        let (open, close) = (key + open, key + close);
        out.push_str(&rest[..=open]);
        let targets: Vec<String> = rest[open + 1..close]
            .split(',')
            .map(str::trim)
            .filter(|t| !t.is_empty() && !t.starts_with("arm64e.x1-"))
            .map(|t| match t.strip_prefix("arm64e-") {
                Some(os) => format!("arm64-{os}"),
                None => t.to_owned(),
            })
            .collect();
        out.push_str(&format!(" {} ", targets.join(", ")));
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

/// The folder of the build tools: `$XDG_CACHE_HOME/forearm-fmu` or `~/.cache/forearm-fmu`.
/// Never inside the repository: zig reports its lib folder relative to the current
/// directory, which cargo-zigbuild hands to bindgen, and fmi-sys's bindgen then finds no
/// `stddef.h` for any target.
pub fn tools_dir() -> Result<PathBuf, String> {
    let cache = match env::var_os("XDG_CACHE_HOME") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env::var_os("HOME").ok_or("HOME is not set")?).join(".cache"),
    };
    let dir = std::path::absolute(cache.join("forearm-fmu")).map_err(|e| e.to_string())?;
    if dir.starts_with(root()) {
        return Err(format!(
            "{}: the build tools must live outside the repository (set XDG_CACHE_HOME)",
            dir.display()
        ));
    }
    Ok(dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use sha2::{Digest, Sha256};
    use std::io::Read as _;

    /// Every function the FMI 3.0 and 2.0 headers declare (`FMIx_Export <type> <name>;`),
    /// from the copies fmi-sys builds against.
    fn standard_functions() -> Vec<String> {
        let metadata = Command::new(env!("CARGO"))
            .args(["metadata", "--format-version", "1", "--offline"])
            .current_dir(root())
            .output()
            .expect("cargo metadata runs");
        let metadata: serde_json::Value =
            serde_json::from_slice(&metadata.stdout).expect("cargo metadata gives JSON");
        let manifest = metadata["packages"]
            .as_array()
            .expect("packages")
            .iter()
            .find(|p| p["name"] == "fmi-sys")
            .and_then(|p| p["manifest_path"].as_str())
            .expect("fmi-sys is a dependency");
        let folder = Path::new(manifest).parent().expect("a folder");
        let mut names = vec![];
        for header in [
            "fmi-standard3/headers/fmi3Functions.h",
            "fmi-standard2/headers/fmi2Functions.h",
        ] {
            let text = fs::read_to_string(folder.join(header)).expect("the header reads");
            for line in text.lines() {
                let words: Vec<&str> = line.split_whitespace().collect();
                if let ["FMI3_Export" | "FMI2_Export", _, name] = words[..] {
                    names.push(name.trim_end_matches(';').to_owned());
                }
            }
        }
        names.sort();
        names
    }

    /// Whether the code directory of an arm64 Mach-O library's ad-hoc signature (the one
    /// the linker writes, SHA-256 per 4 KiB page) matches the file's pages.
    fn adhoc_signature_matches(data: &[u8]) -> bool {
        let u32_at = |bytes: &[u8], at: usize, big: bool| {
            let word: [u8; 4] = bytes[at..at + 4].try_into().expect("four bytes");
            if big {
                u32::from_be_bytes(word)
            } else {
                u32::from_le_bytes(word)
            }
        };
        const LC_CODE_SIGNATURE: u32 = 0x1d;
        const CODE_DIRECTORY: u32 = 0xfade_0c02;
        let commands = u32_at(data, 16, false) as usize;
        let mut at = 32;
        let mut signature = None;
        for _ in 0..commands {
            if u32_at(data, at, false) == LC_CODE_SIGNATURE {
                let offset = u32_at(data, at + 8, false) as usize;
                let size = u32_at(data, at + 12, false) as usize;
                signature = Some(&data[offset..offset + size]);
            }
            at += u32_at(data, at + 4, false) as usize;
        }
        let Some(blob) = signature else {
            return false;
        };
        let blobs = u32_at(blob, 8, true) as usize;
        (0..blobs)
            .map(|k| &blob[u32_at(blob, 16 + 8 * k, true) as usize..])
            .filter(|directory| u32_at(directory, 0, true) == CODE_DIRECTORY)
            .all(|directory| {
                let hashes = u32_at(directory, 16, true) as usize;
                let slots = u32_at(directory, 28, true) as usize;
                let limit = u32_at(directory, 32, true) as usize;
                let (size, kind, page) = (directory[36], directory[37], directory[39]);
                let page = 1 << page;
                size == 32
                    && kind == 2
                    && slots == limit.div_ceil(page)
                    && (0..slots).all(|n| {
                        let digest = Sha256::digest(&data[n * page..limit.min((n + 1) * page)]);
                        directory[hashes + 32 * n..hashes + 32 * (n + 1)] == digest[..]
                    })
            })
    }

    /// The largest library allowed: the controller, 1.07 MB on x86_64 Windows and Linux since
    /// it carries the plant's equations and integrator for its internal model, the
    /// predictor's matrix exponential and the schedule (issue 16); the plant 0.87 MB.
    const MAX_LIBRARY_BYTES: usize = 1_500_000;

    /// The libraries of every platform in every distributable FMU: the right object format
    /// and architecture, stripped to at most [`MAX_LIBRARY_BYTES`], exporting exactly the
    /// standard's functions, on Linux no glibc symbol newer than 2.17, on arm64 macOS a
    /// signature that matches. Ignored by the plain test run: `cargo xtask test` builds
    /// target/fmu-dist/ first and then runs it; without target/fmu-dist/ it fails.
    #[test]
    #[ignore = "needs target/fmu-dist/ from cargo xtask dist (cargo xtask test runs both)"]
    fn every_platform_library_is_small_and_exports_only_the_fmi_functions() {
        let expected = standard_functions();
        assert_eq!(expected.len(), 75 + 44, "FMI 3.0 and 2.0 functions");
        for fmu in fmu::forearm_fmus() {
            let identifier = fmu.description.model_identifier;
            for (suffix, standard) in [("", Standard::Fmi3), ("_fmi2", Standard::Fmi2)] {
                let path = dist_dir().join(format!("{identifier}{suffix}.fmu"));
                let file = fs::File::open(&path)
                    .unwrap_or_else(|e| panic!("{}: {e} (run cargo xtask dist)", path.display()));
                let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
                let names: Vec<String> = zip
                    .file_names()
                    .map(|name| name.map(|n| n.into_owned()))
                    .collect::<Result<_, _>>()
                    .expect("the entry names read");
                let binaries: Vec<_> = names
                    .iter()
                    .filter(|n| n.starts_with("binaries/"))
                    .collect();
                assert_eq!(
                    binaries.len(),
                    TARGETS.len(),
                    "{}: {binaries:?}",
                    path.display()
                );
                for target in &TARGETS {
                    let name = format!(
                        "binaries/{}/{}",
                        target.platform.directory(standard),
                        target.file_names(identifier).1
                    );
                    let mut data = vec![];
                    zip.by_name(&name)
                        .unwrap_or_else(|e| panic!("{}: {name}: {e}", path.display()))
                        .read_to_end(&mut data)
                        .expect("the library reads");
                    let what = format!("{}: {name}", path.display());
                    let library = inspect(&data).unwrap_or_else(|e| panic!("{what}: {e}"));
                    assert_eq!(library.format, target.format, "{what}");
                    assert_eq!(library.architecture, target.architecture, "{what}");
                    assert!(library.stripped, "{what}: not stripped");
                    assert!(
                        data.len() <= MAX_LIBRARY_BYTES,
                        "{what}: {} bytes",
                        data.len()
                    );
                    assert_eq!(library.exports, expected, "{what}: exports");
                    if (target.format, target.architecture)
                        == (BinaryFormat::MachO, Architecture::Aarch64)
                    {
                        assert!(adhoc_signature_matches(&data), "{what}: signature");
                    }
                    if target.format == BinaryFormat::Elf {
                        let glibc = library.newest_glibc.expect("needs glibc");
                        assert!(
                            glibc <= (2, 17),
                            "{what}: needs GLIBC_{}.{}",
                            glibc.0,
                            glibc.1
                        );
                    }
                }
            }
        }
    }
}
