//! 3MF package of a part's solid, the slicers' native format: units and the part's name inside.
//!
//! Takes a `crate::solid::Mesh` (the same solid the STL writes: shared vertices, outward
//! counter-clockwise triangles) and the design's name; gives a ZIP with the three parts of the
//! 3MF core specification: `[Content_Types].xml`, `_rels/.rels` (pointing at the model) and
//! `3D/3dmodel.model` (one `<object>` named after the design, `unit="millimeter"`, one build
//! item). Vertices are written with 6 decimals (−0 as 0). The bytes depend on the mesh alone:
//! the entries come in that fixed order, each with the ZIP's earliest date (1980-01-01 00:00)
//! and fixed permissions, deflated.

use crate::geom::format::write_fixed;
use crate::solid::Mesh;
use std::io::{self, Cursor, Write};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// Path of the model part inside the package.
pub const MODEL_PATH: &str = "3D/3dmodel.model";

/// The core specification's namespace of the model XML.
const CORE_NAMESPACE: &str = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02";

const CONTENT_TYPES: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
 <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
 <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"#;

const RELS: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
 <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"#;

/// Writes `mesh` as a 3MF package whose object is called `name` to `w`.
pub fn write(mesh: &Mesh, name: &str, mut w: impl Write) -> io::Result<()> {
    let options = SimpleFileOptions::DEFAULT
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::DEFAULT)
        .unix_permissions(0o644);
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let parts = [
        ("[Content_Types].xml", CONTENT_TYPES.to_string()),
        ("_rels/.rels", RELS.to_string()),
        (MODEL_PATH, model_xml(mesh, name)),
    ];
    for (path, text) in parts {
        zip.start_file(path, options).map_err(io::Error::other)?;
        zip.write_all(text.as_bytes())?;
    }
    let bytes = zip.finish().map_err(io::Error::other)?.into_inner();
    w.write_all(&bytes)?;
    w.flush()
}

/// The model part: one mesh object named `name`, in millimetres, placed once.
pub fn model_xml(mesh: &Mesh, name: &str) -> String {
    let name = escape(name);
    let mut s = String::with_capacity(64 * (mesh.vertices.len() + mesh.triangles.len()) + 512);
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<model unit=\"millimeter\" xml:lang=\"en-US\" xmlns=\"{CORE_NAMESPACE}\">\n"
    ));
    s.push_str(&format!(" <metadata name=\"Title\">{name}</metadata>\n"));
    s.push_str(" <metadata name=\"Application\">pulleygen</metadata>\n");
    s.push_str(" <resources>\n");
    s.push_str(&format!(
        "  <object id=\"1\" name=\"{name}\" type=\"model\">\n   <mesh>\n    <vertices>\n"
    ));
    for v in &mesh.vertices {
        s.push_str("     <vertex");
        for (axis, value) in [("x", v.x), ("y", v.y), ("z", v.z)] {
            s.push_str(&format!(" {axis}=\""));
            write_fixed(&mut s, value, 6);
            s.push('"');
        }
        s.push_str("/>\n");
    }
    s.push_str("    </vertices>\n    <triangles>\n");
    for [a, b, c] in &mesh.triangles {
        s.push_str(&format!(
            "     <triangle v1=\"{a}\" v2=\"{b}\" v3=\"{c}\"/>\n"
        ));
    }
    s.push_str("    </triangles>\n   </mesh>\n  </object>\n </resources>\n");
    s.push_str(" <build>\n  <item objectid=\"1\"/>\n </build>\n</model>\n");
    s
}

/// `text` with the five XML special characters replaced by entities.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solid::mesh::Point3;
    use std::io::Read;

    fn tetrahedron() -> Mesh {
        Mesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(0.0, 3.0, 0.0),
                Point3::new(0.0, 0.0, -0.0),
            ],
            triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        }
    }

    fn package(name: &str) -> Vec<u8> {
        let mut bytes = Vec::new();
        write(&tetrahedron(), name, &mut bytes).expect("write");
        bytes
    }

    #[test]
    fn package_holds_the_three_parts_in_order_with_a_fixed_date() {
        let bytes = package("a");
        let mut zip = zip::ZipArchive::new(Cursor::new(&bytes)).expect("zip");
        let names: Vec<String> = (0..zip.len())
            .map(|i| zip.by_index(i).expect("entry").name().to_string())
            .collect();
        assert_eq!(names, ["[Content_Types].xml", "_rels/.rels", MODEL_PATH]);
        for i in 0..zip.len() {
            let entry = zip.by_index(i).expect("entry");
            let t = entry.last_modified().expect("date");
            assert_eq!((t.year(), t.month(), t.day(), t.hour()), (1980, 1, 1, 0));
        }
        // The relationship points at the model part by its absolute package path.
        let mut rels = String::new();
        zip.by_name("_rels/.rels")
            .expect("rels")
            .read_to_string(&mut rels)
            .expect("utf8");
        assert!(rels.contains(&format!("Target=\"/{MODEL_PATH}\"")));
    }

    #[test]
    fn same_mesh_gives_same_bytes() {
        assert_eq!(package("a"), package("a"));
        assert_ne!(package("a"), package("b"));
    }

    #[test]
    fn model_names_the_object_in_millimetres() {
        let xml = model_xml(&tetrahedron(), "p<&>\"'");
        assert!(xml.contains("unit=\"millimeter\""));
        assert!(xml.contains("name=\"p&lt;&amp;&gt;&quot;&apos;\" type=\"model\""));
        assert_eq!(xml.matches("<vertex ").count(), 4);
        assert_eq!(xml.matches("<triangle ").count(), 4);
        assert!(xml.contains("<vertex x=\"0.000000\" y=\"3.000000\" z=\"0.000000\"/>"));
        assert!(!xml.contains("-0.000000"));
        assert!(xml.contains("<triangle v1=\"0\" v2=\"2\" v3=\"1\"/>"));
    }
}
