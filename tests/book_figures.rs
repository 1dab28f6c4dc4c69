//! The figures of the derivation book are committed; they must not be stale.
//! Regenerate with `cargo run -- book-figures` and commit the result.

use std::path::{Path, PathBuf};

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    out.sort();
    out
}

#[test]
fn book_figures_are_up_to_date() {
    let book = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/derivations/figures"));
    let tmp = std::env::temp_dir().join(format!("skewwind-book-figures-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let written = skewwind::figures::book_figures(&tmp).unwrap();
    // 8 fit figures (4 fits x 2 views), 1 flutter figure, one per mode.
    assert_eq!(written.len(), 8 + 1 + skewwind::figures::MODES.len());
    let mut stale = Vec::new();
    for sub in ["fits", "flutter", "modes"] {
        let fresh = files_under(&tmp.join(sub));
        let committed = files_under(&book.join(sub));
        let names = |v: &[PathBuf]| -> Vec<String> {
            v.iter()
                .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
                .collect()
        };
        assert_eq!(
            names(&committed),
            names(&fresh),
            "derivations/figures/{sub} has other files than `cargo run -- book-figures` writes"
        );
        for path in fresh {
            let name = path.file_name().unwrap();
            let new = std::fs::read(&path).unwrap();
            assert!(new.starts_with(b"<svg"), "{} is not an SVG", path.display());
            if std::fs::read(book.join(sub).join(name)).ok() != Some(new) {
                stale.push(format!("{sub}/{}", name.to_string_lossy()));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(
        stale.is_empty(),
        "stale book figures {stale:?}: run `cargo run -- book-figures` and commit the result"
    );
}

#[test]
fn regenerating_gives_the_same_bytes() {
    let svg = || {
        let model = skewwind::coefficients::load(skewwind::figures::FLUTTER_MODEL).unwrap();
        let f = skewwind::formulation::default_formulation();
        skewwind::figures::flutter_figure(&[f], model.as_ref(), 0.0, 15.0).unwrap()
    };
    let (a, b) = (svg(), svg());
    assert!(a.len() > 10_000 && a.contains("kP1") && a.contains("k2A3"));
    assert_eq!(a, b);
}
