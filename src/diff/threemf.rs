//! 3MF: the mesh of the package's model part, compared as the STL's (`stl::compare_meshes`).
//!
//! Reads the ZIP, the part `3D/3dmodel.model` (at most `input::DIFF_LIMIT` bytes inflated), and from it every `<vertex x= y= z=>` and
//! `<triangle v1= v2= v3=>` in document order; the model's unit must be millimetres (the 3MF
//! default when the attribute is absent).

use super::stl::{StlMesh, compare_meshes};
use super::{Diff, DiffError, read};
use crate::export::threemf::MODEL_PATH;
use crate::spec::input::{DIFF_LIMIT, read_capped, size_text};
use std::path::Path;

pub fn compare(pa: &Path, pb: &Path, tol: f64) -> Result<Diff, DiffError> {
    Ok(compare_meshes(&parse(pa)?, &parse(pb)?, tol))
}

fn parse(path: &Path) -> Result<StlMesh, DiffError> {
    let bad = |e: String| DiffError::Parse(path.to_path_buf(), "3MF", e);
    let bytes = read(path)?;
    let mut zip =
        zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| bad(e.to_string()))?;
    let entry = zip
        .by_name(MODEL_PATH)
        .map_err(|e| bad(format!("{MODEL_PATH}: {e}")))?;
    // A small package can inflate to gigabytes: the declared size is checked before anything is
    // inflated, and the inflating stops at the limit whatever the header says.
    if entry.size() > DIFF_LIMIT {
        return Err(bad(format!(
            "{MODEL_PATH} inflates to {}: expected at most {} (a model part pulleygen reads)",
            size_text(entry.size()),
            size_text(DIFF_LIMIT)
        )));
    }
    let bytes = read_capped(entry, DIFF_LIMIT, "a model part pulleygen reads")
        .map_err(|e| bad(format!("{MODEL_PATH}: {e}")))?;
    let xml = String::from_utf8(bytes).map_err(|e| bad(format!("{MODEL_PATH}: {e}")))?;
    mesh_of(&xml).map_err(bad)
}

/// The mesh of a model part's XML.
fn mesh_of(xml: &str) -> Result<StlMesh, String> {
    let model = tags(xml, "model")
        .into_iter()
        .next()
        .ok_or("no <model> element")??;
    let unit = attribute(model, "unit").unwrap_or("millimeter");
    if unit != "millimeter" {
        return Err(format!("unit {unit:?}, not millimeter"));
    }
    let mut vertices = Vec::new();
    for tag in tags(xml, "vertex") {
        let tag = tag?;
        let mut v = [0.0; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            v[k] = number(tag, axis)?;
        }
        vertices.push(v);
    }
    let mut triangles = Vec::new();
    for tag in tags(xml, "triangle") {
        let tag = tag?;
        let mut t = [0u32; 3];
        for (k, key) in ["v1", "v2", "v3"].iter().enumerate() {
            t[k] = number(tag, key)?;
            if t[k] as usize >= vertices.len() {
                return Err(format!("triangle vertex {} out of range", t[k]));
            }
        }
        triangles.push(t);
    }
    Ok(StlMesh {
        vertices,
        triangles,
    })
}

/// The text between `<name` and `>` of every element `name`, in document order.
fn tags<'a>(xml: &'a str, name: &str) -> Vec<Result<&'a str, String>> {
    let open = format!("<{name}");
    let mut found = Vec::new();
    for (at, _) in xml.match_indices(open.as_str()) {
        let rest = &xml[at + open.len()..];
        if !rest
            .chars()
            .next()
            .is_some_and(|c| c.is_whitespace() || c == '/' || c == '>')
        {
            continue;
        }
        found.push(
            rest.find('>')
                .map(|end| &rest[..end])
                .ok_or_else(|| format!("unterminated <{name}>")),
        );
    }
    found
}

/// The value of `key="…"` in a tag's text.
fn attribute<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!(" {key}=\"");
    let start = tag.find(&pat)? + pat.len();
    tag[start..].find('"').map(|end| &tag[start..start + end])
}

fn number<T: std::str::FromStr>(tag: &str, key: &str) -> Result<T, String> {
    let v = attribute(tag, key).ok_or_else(|| format!("<{tag}> has no {key}"))?;
    v.parse()
        .map_err(|_| format!("{key}=\"{v}\" is not a number"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CUBE_CORNER: &str = r#"<?xml version="1.0"?><model unit="millimeter" xmlns="x">
<resources><object id="1"><mesh><vertices>
<vertex x="0" y="0" z="0"/><vertex x="1.5" y="0" z="0"/><vertex x="0" y="1" z="0"/>
<vertex x="0" y="0" z="1"/></vertices><triangles>
<triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/>
<triangle v1="1" v2="2" v3="3"/><triangle v1="0" v2="3" v3="2"/>
</triangles></mesh></object></resources></model>"#;

    #[test]
    fn reads_vertices_and_triangles_in_order() {
        let m = mesh_of(CUBE_CORNER).expect("mesh");
        assert_eq!(m.vertices.len(), 4);
        assert_eq!(m.vertices[1], [1.5, 0.0, 0.0]);
        assert_eq!(
            m.triangles,
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]
        );
    }

    fn package(dir: &Path, name: &str, x: f64) -> std::path::PathBuf {
        use crate::solid::mesh::Point3;
        let mesh = crate::solid::Mesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(x, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(0.0, 0.0, 1.0),
            ],
            triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        };
        let path = dir.join(format!("{name}.3mf"));
        let mut bytes = Vec::new();
        crate::export::threemf::write(&mesh, name, &mut bytes).expect("write");
        std::fs::write(&path, bytes).expect("save");
        path
    }

    #[test]
    fn packages_compare_by_their_mesh() {
        let dir = tempfile::tempdir().expect("tmp");
        let a = package(dir.path(), "a", 1.5);
        let same = package(dir.path(), "b", 1.5);
        let moved = package(dir.path(), "c", 1.5 + 1e-3);
        assert!(
            compare(&a, &same, 1e-6)
                .expect("compare")
                .within_tolerance()
        );
        let d = compare(&a, &moved, 1e-6).expect("compare");
        assert!(!d.within_tolerance());
        assert!(d.largest > 1e-4, "{d:?}");
        assert!(
            compare(&a, &moved, 1e-2)
                .expect("compare")
                .within_tolerance()
        );
    }

    #[test]
    fn refuses_other_units_and_bad_indices() {
        let inch = CUBE_CORNER.replace("millimeter", "inch");
        assert!(mesh_of(&inch).expect_err("inch").contains("inch"));
        let bad = CUBE_CORNER.replace("v3=\"1\"", "v3=\"9\"");
        assert!(mesh_of(&bad).expect_err("index").contains("out of range"));
        let nan = CUBE_CORNER.replace("x=\"1.5\"", "x=\"a\"");
        assert!(mesh_of(&nan).expect_err("number").contains("not a number"));
    }
}
