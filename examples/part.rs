//! Builds the paper's optimum (N = 450) with the default part parameters and writes its DXF
//! plates and STL solid to /tmp/part/ (or the folder given as the first argument).
//!
//! `cargo run --release --example part [DIR]`

use pulleygen::export::{dxf, stl};
use pulleygen::model::{Design, PartParams, SolverOptions};
use pulleygen::part;
use pulleygen::profile::{self, outline};
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "/tmp/part".into()),
    );
    std::fs::create_dir_all(&dir)?;
    let design = Design::paper_optimum();
    let profile = profile::solve(&design, &SolverOptions::default());
    let outline = outline::close(&profile);
    let params = PartParams::default();

    let start = Instant::now();
    let part = part::build(&outline, &params, std::f64::consts::FRAC_PI_2)?;
    let built = start.elapsed();
    let mesh = pulleygen::solid::solid(&part)?.mesh;
    let meshed = start.elapsed();
    let plates = part::plates(&part, "optimal")?;
    let mut dxf_bytes = Vec::new();
    dxf::write(&plates, &mut dxf_bytes)?;
    let mut stl_bytes = Vec::new();
    stl::write(&mesh, &mut stl_bytes)?;
    let total = start.elapsed();

    std::fs::write(dir.join("optimal.dxf"), &dxf_bytes)?;
    std::fs::write(dir.join("optimal.stl"), &stl_bytes)?;
    println!(
        "part {:.1} ms, mesh {:.1} ms, all (part+mesh+plates+DXF+STL bytes) {:.1} ms",
        built.as_secs_f64() * 1e3,
        (meshed - built).as_secs_f64() * 1e3,
        total.as_secs_f64() * 1e3
    );
    println!(
        "mesh: {} vertices, {} triangles, volume {:.4} mm³, STL {} bytes, DXF {} bytes",
        mesh.vertices.len(),
        mesh.triangles.len(),
        mesh.volume(),
        stl_bytes.len(),
        dxf_bytes.len()
    );
    for p in &plates.plates {
        println!(
            "plate {:<9} t = {:.2} mm, centre ({:.3}, {:.3}), {} cuts, {} engravings",
            p.name,
            p.thickness,
            p.center.x,
            p.center.y,
            p.cut.len(),
            p.engrave.len()
        );
    }
    println!("wrote {}", dir.display());
    Ok(())
}
