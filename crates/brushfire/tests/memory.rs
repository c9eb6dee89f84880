//! Reading a file never allocates more than a small multiple of what its
//! size can justify: a counting allocator measures the peak of every read.
//! (One test in this binary, so that no other test's allocations count.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use brushfire::generate;
use brushfire::io::hexex::Numbers;
use brushfire::io::write::write_complex;
use brushfire::pipeline::Options;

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
    let r = brushfire::analysis::load(path)
        .map(|_| ())
        .map_err(|e| e.to_string());
    (PEAK.load(Ordering::SeqCst) - base, r)
}

const MEDIT: &str = "MeshVersionFormatted 1\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n\
1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n";

const VTK: &str = "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n\
POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n\
CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";

const OVM: &str =
    "OVM ASCII\nVertices\n8\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n\
Edges\n12\n0 1\n1 2\n2 3\n3 0\n4 5\n5 6\n6 7\n7 4\n0 4\n1 5\n2 6\n3 7\n\
Faces\n6\n4 0 2 4 6\n4 8 10 12 14\n4 18 10 21 3\n4 16 15 23 6\n4 20 12 23 5\n4 0 18 9 17\n\
Polyhedra\n1\n6 1 2 5 6 9 10\n";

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
    let mesh = generate::cube().hex_mesh(1).unwrap();
    let param = generate::tetrahedralize(&mesh, PathBuf::from("c.hexex"));
    let (nv, nt) = (param.positions.len(), param.tets.len());
    let hexex = param.render(Numbers::Exact);
    for huge in [
        "1000000000000",
        "18446744073709551615",
        "4611686018427387904",
    ] {
        for (name, text) in [
            (
                "v.mesh",
                MEDIT.replace("Vertices\n8", &format!("Vertices\n{huge}")),
            ),
            (
                "h.mesh",
                MEDIT.replace("Hexahedra\n1", &format!("Hexahedra\n{huge}")),
            ),
            ("p.vtk", VTK.replace("POINTS 8", &format!("POINTS {huge}"))),
            (
                "c.vtk",
                VTK.replace("CELLS 1 9", &format!("CELLS {huge} 9")),
            ),
            (
                "s.vtk",
                VTK.replace("CELLS 1 9", &format!("CELLS 1 {huge}")),
            ),
            (
                "t.vtk",
                VTK.replace("CELL_TYPES 1", &format!("CELL_TYPES {huge}")),
            ),
            (
                "v.ovm",
                OVM.replace("Vertices\n8", &format!("Vertices\n{huge}")),
            ),
            ("e.ovm", OVM.replace("Edges\n12", &format!("Edges\n{huge}"))),
            ("f.ovm", OVM.replace("Faces\n6", &format!("Faces\n{huge}"))),
            (
                "k.ovm",
                OVM.replace("Faces\n6\n4 0", &format!("Faces\n6\n{huge} 0")),
            ),
            (
                "p.ovm",
                OVM.replace("Polyhedra\n1", &format!("Polyhedra\n{huge}")),
            ),
            (
                "q.ovm",
                OVM.replace("Polyhedra\n1\n6", &format!("Polyhedra\n1\n{huge}")),
            ),
            (
                "v.hexex",
                hexex.replacen(&format!("{nv}\n"), &format!("{huge}\n"), 1),
            ),
            (
                "t.hexex",
                hexex.replace(&format!("\n{nt}\n"), &format!("\n{huge}\n")),
            ),
            ("w.hexex", format!("{hexex}{huge}\n0 1 2 0\n")),
            ("f.hexex", format!("{hexex}{huge} 0 0\n0\n")),
        ] {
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
    let big = generate::staircase().hex_mesh(6).unwrap();
    let c = brushfire::hex::run(&big, &Options::default()).unwrap();
    let raw = generate::tetrahedralize(&generate::cube().hex_mesh(5).unwrap(), PathBuf::from("p"));
    let hexex = dir.join("p.hexex");
    std::fs::write(&hexex, raw.render(Numbers::Exact)).unwrap();
    let mut files = vec![hexex];
    for ext in ["mesh", "vtk"] {
        let p = dir.join(format!("staircase.{ext}"));
        write_complex(&big, &c.mc, &p).unwrap();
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
