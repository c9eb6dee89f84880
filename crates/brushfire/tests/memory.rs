//! Reading a file never allocates more than a small multiple of what its
//! size can justify: a counting allocator measures the peak of every read.
//! (One test in this binary, so that no other test's allocations count.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

#[path = "common/hostile.rs"]
mod hostile;

use brushfire::{generate, run, write, Input, Options, ReadOptions, WriteOptions};

/// The system allocator, counting the bytes live and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The peak of bytes allocated beyond those live before, while loading `path`.
fn peak_of_loading(path: &Path) -> (usize, Result<(), String>) {
    let base = LIVE.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let r = Input::read(path, &ReadOptions::default())
        .map(|_| ())
        .map_err(|e| e.to_string());
    (PEAK.load(Ordering::SeqCst) - base, r)
}

#[test]
fn reading_allocates_a_small_multiple_of_the_file_size() {
    let dir = std::env::temp_dir().join(format!("brushfire-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = |name: &str, text: &str| -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };

    // Huge counts in files of a few hundred bytes: refused, allocating
    // almost nothing (before, up to 24 TB was asked for, or the count's
    // arithmetic overflowed).
    let param = generate::cube().parametrization(1).unwrap();
    let (nv, nt) = (param.positions.len(), param.tets.len());
    let hexex = param.to_hexex(&WriteOptions::default());
    for huge in [
        "1000000000000",
        "18446744073709551615",
        "4611686018427387904",
    ] {
        for (name, text) in hostile::huge_counts(huge, &hexex, nv, nt) {
            let path = file(name, &text);
            let (peak, r) = peak_of_loading(&path);
            assert!(r.is_err(), "{name} with {huge} is refused");
            assert!(
                peak < 64 * 1024 + 64 * text.len(),
                "{name} with count {huge}: {peak} bytes for a file of {}",
                text.len()
            );
        }
    }

    // Valid files of each format: the reader and the mesh built from it
    // stay within a small multiple of the file's size.
    let big = generate::staircase().input(6).unwrap();
    let c = run(&big, &Options::default()).unwrap();
    let raw = generate::cube().parametrization(5).unwrap();
    let hexex = dir.join("p.hexex");
    std::fs::write(&hexex, raw.to_hexex(&WriteOptions::default())).unwrap();
    let mut files = vec![hexex];
    for ext in ["mesh", "vtk"] {
        let p = dir.join(format!("staircase.{ext}"));
        write(&c.mc(), &p, &WriteOptions::default()).unwrap();
        files.push(p);
    }
    for path in files {
        let size = std::fs::metadata(&path).unwrap().len() as usize;
        let (peak, r) = peak_of_loading(&path);
        assert!(r.is_ok(), "{}: {r:?}", path.display());
        assert!(
            peak < 48 * size,
            "{}: {peak} bytes at the peak for a file of {size}",
            path.display()
        );
        eprintln!(
            "{}: peak {:.1} × its size",
            path.display(),
            peak as f64 / size as f64
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
