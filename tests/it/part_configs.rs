//! Every config in configs/ gives a part whose solid is watertight with the layer volume and
//! whose plates write as a readable DXF (search specs, which describe searches, and robot specs
//! are skipped).

use crate::part_support::*;
use pulleygen::part;

#[test]
fn every_config_makes_a_closed_solid_and_plates() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("configs/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .filter(|p| !p.to_string_lossy().contains("search"))
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("robot-"))
        })
        .collect();
    paths.sort();
    assert!(paths.len() >= 2);
    for path in paths {
        let spec = pulleygen::spec::load(&path).expect("spec");
        let part = spec_part(&spec);
        let mesh = pulleygen::solid::solid(&part)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .mesh;
        let expected = independent_volume(&part);
        assert!(
            (mesh.volume() - expected).abs() < 1e-4 * expected,
            "{}: volume {} vs {expected}",
            path.display(),
            mesh.volume()
        );
        let (_, read) = stl_round_trip(&mesh);
        let (verts, tris) = stl_arrays(&read);
        let topo = parry_topology(&verts, &tris).expect("topology");
        assert_eq!(topo.open_half_edges, 0, "{}", path.display());
        assert_eq!(verts.len(), mesh.vertices.len(), "{}", path.display());
        let plates = part::plates(&part, &spec.name).expect("plates");
        let mut bytes = Vec::new();
        pulleygen::export::dxf::write(&plates, &mut bytes).expect("dxf");
        let d = dxf::Drawing::load(&mut std::io::Cursor::new(&bytes)).expect("reads back");
        assert!(d.entities().count() >= 8, "{}", path.display());
    }
}
