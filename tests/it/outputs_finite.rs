//! No NaN or infinity reaches an output file: every config, an unsatisfied set and an invalid
//! part are built and their files scanned for Rust's float spellings ("NaN", "inf", "-inf").

use crate::common::*;

/// Positions of `NaN` or a standalone `inf` in `text`.
fn non_finite_tokens(text: &str) -> Vec<usize> {
    let bytes = text.as_bytes();
    let mut hits: Vec<usize> = text.match_indices("NaN").map(|(i, _)| i).collect();
    for (i, _) in text.match_indices("inf") {
        let before = i.checked_sub(1).map(|j| bytes[j]);
        let after = bytes.get(i + 3).copied();
        let word_char = |c: Option<u8>| c.is_some_and(|c| c.is_ascii_alphabetic() || c == b'_');
        if !word_char(before) && !word_char(after) {
            hits.push(i);
        }
    }
    hits
}

#[test]
fn the_scanner_finds_non_finite_numbers() {
    assert_eq!(non_finite_tokens("x=1.5 y=NaN"), vec![8]);
    assert_eq!(non_finite_tokens("r -inf mm"), vec![3]);
    assert!(non_finite_tokens("info, infinite, define").is_empty());
}

#[test]
fn no_output_file_holds_nan_or_infinity() {
    let dir = tempfile::tempdir().expect("tmp");
    let mut specs = pulley_configs();
    let steep = dir.path().join("steep.yaml");
    std::fs::write(
        &steep,
        optimal_with("dc: -0.09", "dc: -0.2").replace("name: optimal", "name: steep"),
    )
    .expect("write");
    let tight = dir.path().join("tight.yaml");
    let tight_text = optimal_with(
        "  unsolvable: clamp",
        "  unsolvable: clamp\npart:\n  cable: {min_bend_radius: 40}",
    )
    .replace("name: optimal", "name: tight");
    std::fs::write(&tight, tight_text).expect("write");
    specs.extend([steep, tight]);
    for spec in &specs {
        let o = run_in(
            dir.path(),
            &[
                "build",
                spec.to_str().expect("utf8"),
                "-o",
                "out",
                "--allow-invalid",
            ],
        );
        assert!(
            o.status.code().is_some_and(|c| c <= 1),
            "{}: {}",
            spec.display(),
            stderr(&o)
        );
    }
    let out = dir.path().join("out");
    let files = files_under(&out);
    assert!(files.len() >= 4 * (specs.len() - 1), "{files:?}");
    let binary = |f: &&std::path::PathBuf| {
        let name = f.to_string_lossy();
        name.ends_with(".stl") || name.ends_with(".3mf")
    };
    for f in files.iter().filter(|f| !binary(f)) {
        let text = std::fs::read_to_string(out.join(f)).expect("text output");
        let hits = non_finite_tokens(&text);
        assert!(
            hits.is_empty(),
            "{}: non-finite number near {:?}",
            f.display(),
            hits.first()
                .map(|&i| &text[i.saturating_sub(40)..(i + 20).min(text.len())])
        );
    }
    for f in files
        .iter()
        .filter(|f| f.to_string_lossy().ends_with(".3mf"))
    {
        let bytes = std::fs::read(out.join(f)).expect("3mf");
        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("zip");
        let mut text = String::new();
        std::io::Read::read_to_string(
            &mut zip.by_name("3D/3dmodel.model").expect("model"),
            &mut text,
        )
        .expect("utf8 model");
        assert!(non_finite_tokens(&text).is_empty(), "{}", f.display());
    }
    for f in files
        .iter()
        .filter(|f| f.to_string_lossy().ends_with(".stl"))
    {
        let mut file = std::fs::File::open(out.join(f)).expect("stl");
        let mesh = stl_io::read_stl(&mut file).expect("readable STL");
        assert!(
            mesh.vertices
                .iter()
                .all(|v| (0..3).all(|i| v[i].is_finite())),
            "{}",
            f.display()
        );
    }
}
