//! The viewer page in a real headless browser (Debian's `chromium`): it
//! loads without errors, draws, and its explode slider changes the picture.
//! Skipped with a message when chromium is absent, unless
//! `BRUSHFIRE_REQUIRE_BROWSER=1` (as `.ci/run` sets) makes that a failure.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use brushfire::render::Geometry;
use brushfire::view::{page, Shown};
use brushfire::{generate, Options};

fn chromium() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("chromium"))
        .find(|p| p.is_file())
}

/// Run chromium headless on `url` with `args`; its standard output (kept
/// in a file: a page's DOM is more than a pipe holds).
fn run(chromium: &Path, profile: &Path, url: &str, args: &[&str]) -> String {
    std::fs::create_dir_all(profile).unwrap();
    let stdout = profile.join("stdout");
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--enable-unsafe-swiftshader",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=640,480",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(url)
        .stdout(std::fs::File::create(&stdout).expect("chromium's output file"))
        .stderr(Stdio::null())
        .spawn()
        .expect("start chromium");
    let deadline = Instant::now() + Duration::from_secs(60);
    while child.try_wait().expect("wait for chromium").is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("chromium did not finish within a minute on {url}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    String::from_utf8_lossy(&std::fs::read(&stdout).expect("chromium's output")).into_owned()
}

/// The page's title: how the page reports errors and what it drew.
fn title(dom: &str) -> &str {
    let start = dom.find("<title>").map_or(0, |i| i + 7);
    let end = dom[start..].find("</title>").map_or(start, |i| start + i);
    &dom[start..end]
}

#[test]
fn the_viewer_loads_draws_and_explodes_in_chromium() {
    let Some(chromium) = chromium() else {
        let required = std::env::var("BRUSHFIRE_REQUIRE_BROWSER").is_ok_and(|v| v == "1");
        assert!(
            !required,
            "chromium is required (BRUSHFIRE_REQUIRE_BROWSER=1) but not on PATH"
        );
        eprintln!("skipped: chromium is not on PATH");
        return;
    };
    let dir = std::env::temp_dir().join(format!("brushfire-browser-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let input = generate::bracket().input(2).unwrap();
    let options = Options {
        base_complex: true,
        ..Options::default()
    };
    let c = brushfire::run(&input, &options).unwrap();
    let mc = Geometry::of(&c.mc());
    let bc = Geometry::of(&c.bc().unwrap());
    let shown = [
        Shown {
            name: "MC",
            geometry: &mc,
        },
        Shown {
            name: "BC",
            geometry: &bc,
        },
    ];
    let html = dir.join("bracket.html");
    std::fs::write(&html, page("bracket", &shown)).unwrap();
    let url = format!("file://{}", html.display());

    // The MC with a click in the middle of the window (a block is there),
    // and the BC exploded beside the MC.
    for (i, hash) in [
        "#explode=0&pick=320,240",
        "#complex=1&explode=0.5&compare=1&other=0",
    ]
    .iter()
    .enumerate()
    {
        let dom = run(
            &chromium,
            &dir.join(format!("profile-dom-{i}")),
            &format!("{url}{hash}"),
            &["--dump-dom"],
        );
        let t = title(&dom);
        let report = t
            .strip_prefix("brushfire view ok drawn=")
            .unwrap_or_else(|| panic!("{hash}: the page reports `{t}`"));
        let mut words = report.split(' ');
        let drawn: usize = words.next().and_then(|n| n.parse().ok()).unwrap();
        assert!(drawn > 10_000, "{hash}: only {drawn} pixels drawn");
        if hash.contains("pick") {
            let picked: i64 = words
                .next()
                .and_then(|w| w.strip_prefix("picked="))
                .and_then(|n| n.parse().ok())
                .unwrap_or_else(|| panic!("{hash}: no pick reported in `{t}`"));
            assert!(
                (0..mc.block_count() as i64).contains(&picked),
                "{hash}: picked {picked}"
            );
            let info = dom.split("<div id=\"info\">").nth(1).unwrap_or("");
            assert!(
                info.starts_with(&format!("MC block {picked}: ")),
                "{hash}: {info:.80}"
            );
        }
    }

    let shot = |name: &str, hash: &str| {
        let file = dir.join(format!("{name}.png"));
        run(
            &chromium,
            &dir.join(format!("profile-{name}")),
            &format!("{url}{hash}"),
            &[&format!("--screenshot={}", file.display())],
        );
        std::fs::read(&file).unwrap_or_else(|e| panic!("no screenshot {}: {e}", file.display()))
    };
    let together = shot("together", "#explode=0");
    let apart = shot("apart", "#explode=0.8");
    assert_eq!(&together[..8], b"\x89PNG\r\n\x1a\n");
    assert_ne!(together, apart, "the explode value changes the picture");
    let _ = std::fs::remove_dir_all(&dir);
}
