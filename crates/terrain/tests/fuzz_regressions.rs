//! Regression inputs found with the `geotiff`, `ascii_grid` and `hgt` fuzz targets
//! (`fuzz/run.sh`), and non-regular files: every file in `tests/data/fuzz/` is read by the
//! reader its name starts with (`geotiff-`, `ascii_grid-`, `hgt-`) and must give a clean error
//! whose message names the file and contains each line of its `.expect` sibling, within a
//! 1 GiB address space (so a huge up-front reservation fails the test); devices, folders and
//! FIFOs must be refused, never read without end or waited on.

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use terrain::{ascii_grid, geotiff, hgt, Dem, DemError, LatLon, ReadLimits};

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz")
}

/// Runs `f` on another thread; panics if it panics or takes more than `secs` seconds.
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(Duration::from_secs(secs)) {
        Ok(r) => r,
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("took more than {secs} s"),
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("panicked"),
    }
}

/// Reads `bytes` with the reader named by the file's prefix, as the fuzz target does.
fn read_as_fuzzed(name: &str, bytes: Vec<u8>) -> Result<Dem, DemError> {
    let limits = ReadLimits::default();
    let path = PathBuf::from(name);
    if name.starts_with("geotiff-") {
        let len = bytes.len() as u64;
        geotiff::read_geotiff_from(Cursor::new(bytes), len, &path, &limits)
    } else if name.starts_with("ascii_grid-") {
        ascii_grid::read_ascii_grid_from(Cursor::new(bytes), &path, &limits)
    } else if name.starts_with("hgt-") {
        // The hgt target's layout: mode byte (low 3 bits 001: repeat the body to a full
        // 1201² tile), latitude and longitude bytes, then the body.
        assert!(
            bytes.len() >= 3,
            "{name}: shorter than the hgt target's 3-byte prefix"
        );
        let body = &bytes[3..];
        let tile: Vec<u8> = if bytes[0] & 7 == 1 && !body.is_empty() {
            body.iter().copied().cycle().take(1201 * 1201 * 2).collect()
        } else {
            body.to_vec()
        };
        let sw = LatLon::new(f64::from(bytes[1] as i8), f64::from(bytes[2] as i8) * 1.5);
        hgt::read_hgt_from(&tile, sw, &path, &limits)
    } else {
        panic!("{name}: name must start with geotiff-, ascii_grid- or hgt-")
    }
}

/// Address-space limit of the child process that reads the stored inputs: a reader that
/// reserves gigabytes for a tiny file (as the GeoTIFF decoder and the ASCII reader did) aborts
/// there instead of passing because the OS hands out untouched pages lazily.
const CHILD_ADDRESS_SPACE_KIB: u64 = 1 << 20;
const CHILD_ENV: &str = "TERRAIN_FUZZ_REGRESSION_CHILD";

#[test]
fn stored_fuzz_inputs_are_clean_errors() {
    if std::env::var_os(CHILD_ENV).is_none() && cfg!(target_os = "linux") {
        // Rerun just this test in a child whose address space is capped with `ulimit -v`.
        let out = std::process::Command::new("sh")
            .arg("-c")
            .arg(format!(
                "ulimit -v {CHILD_ADDRESS_SPACE_KIB} && exec \"$0\" \"$@\""
            ))
            .arg(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "stored_fuzz_inputs_are_clean_errors",
                "--test-threads",
                "1",
            ])
            .env(CHILD_ENV, "1")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "reading the stored inputs under a {CHILD_ADDRESS_SPACE_KIB} KiB address space \
             failed ({}):\n{}\n{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            String::from_utf8_lossy(&out.stdout).contains("1 passed"),
            "the child ran no test: {}",
            String::from_utf8_lossy(&out.stdout)
        );
        return;
    }
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(data_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bin"))
        .collect();
    inputs.sort();
    for input in inputs {
        let name = input.file_name().unwrap().to_string_lossy().into_owned();
        let bytes = std::fs::read(&input).unwrap();
        let expect = std::fs::read_to_string(input.with_extension("expect"))
            .unwrap_or_else(|e| panic!("{name}: no .expect file: {e}"));
        let n = name.clone();
        let msg = match within(10, move || read_as_fuzzed(&n, bytes)) {
            Ok(d) => panic!(
                "{name}: accepted as {} x {}; expected an error",
                d.cols(),
                d.rows()
            ),
            Err(e) => e.to_string(),
        };
        assert!(
            msg.contains(&name),
            "{name}: message does not name the file: {msg}"
        );
        for want in expect
            .lines()
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
        {
            assert!(msg.contains(want), "{name}: message lacks {want:?}:\n{msg}");
        }
    }
}

#[test]
fn non_regular_files_are_refused_without_reading() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("folder.tif");
    std::fs::create_dir(&folder).unwrap();
    let mut cases = vec![PathBuf::from("/dev/zero"), folder];
    #[cfg(unix)]
    {
        // Through the extension a symlink to /dev/zero reached the ASCII reader, which read
        // zeros until memory ran out.
        let link = dir.path().join("zero.asc");
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        cases.push(link);
        let fifo = dir.path().join("N10E105.hgt");
        if std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success())
        {
            // Opening a FIFO blocks until a writer appears.
            cases.push(fifo);
        }
    }
    for p in cases {
        let q = p.clone();
        let msg = within(10, move || Dem::open(&q).map(|_| ()))
            .expect_err("a non-regular file was read")
            .to_string();
        assert!(msg.contains(&p.display().to_string()), "{msg}");
        let q = p.clone();
        let direct = within(10, move || {
            let limits = ReadLimits::default();
            [
                ascii_grid::read_ascii_grid(&q, &limits).map(|_| ()),
                geotiff::read_geotiff(&q, &limits).map(|_| ()),
                hgt::read_hgt(&q, &limits).map(|_| ()),
            ]
        });
        for r in direct {
            assert!(r.is_err(), "{}: read", p.display());
        }
    }
    let e = Dem::open("/dev/zero").unwrap_err().to_string();
    assert!(e.contains("supported: regular files"), "{e}");
}
