//! `pulleygen robot ROBOT [-o DIR]`: designs (or searches) every passing of a robot spec as an
//! antagonistic pair, builds each into DIR/<robot>/<joint>-<cable>/, stacks the parts of each
//! joint on its shaft (DIR/<robot>/shafts/<joint>.stl, one body per part), and writes
//! robot.json (the coupling matrices and angles) and robot.svg.

use super::Outcome;
use anyhow::{Context, bail};
use pulleygen::analysis::pair::{self, PairAnalysis};
use pulleygen::export::{self, outputs::Format};
use pulleygen::model::Partner;
use pulleygen::robot::{self, PassingSource, Robot, coupling, layout};
use pulleygen::spec::Spec;
use std::path::Path;

pub fn run(path: &Path, output: &Path) -> anyhow::Result<Outcome> {
    let robot = robot::spec::load(path)?;
    let dir = output.join(&robot.name);
    let mut designed: Vec<Option<PairAnalysis>> = Vec::new();
    let mut ok = true;
    for p in &robot.passings {
        let name = robot.passing_name(p);
        let Some(spec) = design_spec(&robot, p, &name)? else {
            eprintln!("{name}: the search {} kept no set", p.spec_file.0);
            designed.push(None);
            ok = false;
            continue;
        };
        let partner = spec
            .partner
            .unwrap_or_else(|| Partner::mirror_of(&spec.design));
        let analysis = pair::analyse(spec, partner);
        ok &= build_passing(&analysis, &dir.join(&name))?;
        designed.push(Some(analysis));
    }
    let heights: Vec<Option<f64>> = designed
        .iter()
        .map(|a| a.as_ref().and_then(height))
        .collect();
    let (shafts, collisions) = layout::shafts(&robot, &heights);
    for c in &collisions {
        eprintln!("pulleygen: error: {}: {c}", robot.file.display());
    }
    ok &= collisions.is_empty();
    let bores: Vec<Option<f64>> = designed
        .iter()
        .map(|a| a.as_ref().map(|a| a.first.spec.part.bore_diameter))
        .collect();
    for (shaft, part, bore, first, first_bore) in layout::bore_mismatches(&shafts, &bores) {
        eprintln!(
            "pulleygen: error: {}: on the {shaft} shaft, {part} has a {bore} mm bore and {first} \
             a {first_bore} mm one (part.bore.diameter): one shaft takes one bore",
            robot.file.display()
        );
        ok = false;
    }
    write_shafts(&shafts, &designed, &dir)?;
    let residuals: Vec<_> = designed
        .iter()
        .map(|a| {
            a.as_ref()
                .map(|a| (a.first.validation.rotation.peak.error, a.partner.peak.error))
        })
        .collect();
    let c = coupling::coupling(&robot, &residuals);
    let angles = coupling::angles(&robot, &c);
    write(
        &dir.join("robot.json"),
        &report(&robot, &designed, &shafts, &c, &angles)?,
    )?;
    let svg = pulleygen::render::robot::render(&robot.name, &c, &angles, &shafts);
    write(&dir.join("robot.svg"), svg.as_bytes())?;
    for a in &angles {
        eprintln!(
            "{}: upper-joint coupling {:.3}° with circular pulleys, {:.5}° designed",
            a.joint, a.before_deg, a.after_deg
        );
    }
    Ok(if ok {
        Outcome::Success
    } else {
        Outcome::Failure
    })
}

/// The passing's pulley spec, named after it: the spec itself, or a search's best set.
fn design_spec(robot: &Robot, p: &robot::Passing, name: &str) -> anyhow::Result<Option<Spec>> {
    let mut spec = match &p.source {
        PassingSource::Design(s) => (**s).clone(),
        PassingSource::Search(s) => {
            let result = pulleygen::search::run(s, &())
                .with_context(|| format!("the search {} of {name}", p.spec_file.0))?;
            let Some(best) = result.best else {
                return Ok(None);
            };
            let steps = result
                .stages
                .last()
                .map_or(s.base.solver.steps, |st| st.steps);
            pulleygen::search::spec_of(s, &best.set, steps, "")
        }
    };
    if name.len() > 100 {
        bail!(
            "{}: the part name {name} is longer than 100 characters",
            robot.file.display()
        );
    }
    spec.name = name.to_string();
    Ok(Some(spec))
}

/// Writes every output of a passing into `dir`; false when the pair failed.
fn build_passing(a: &PairAnalysis, dir: &Path) -> anyhow::Result<bool> {
    let passed = a.passed() && a.first.built.is_some();
    let files = pulleygen::jobs::pair::render(a, &Format::ALL, passed)?;
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    for f in &files {
        write(&dir.join(&f.file_name), &f.bytes)?;
    }
    let status = if passed {
        "passed"
    } else {
        "FAILED (report.json has every finding)"
    };
    eprintln!(
        "{}: {status}; e_peak {:+.6} mm, partner {:+.6} mm; wrote {} files to {}",
        a.first.spec.name,
        a.first.validation.rotation.peak.error,
        a.partner.peak.error,
        files.len(),
        dir.display()
    );
    Ok(passed)
}

fn height(a: &PairAnalysis) -> Option<f64> {
    let b = a.first.built.as_ref()?;
    pulleygen::solid::Stack::of(&b.part)
        .ok()
        .map(|s| s.placement.height)
}

fn write_shafts(
    shafts: &[robot::Shaft],
    designed: &[Option<PairAnalysis>],
    dir: &Path,
) -> anyhow::Result<()> {
    let folder = dir.join("shafts");
    std::fs::create_dir_all(&folder)
        .with_context(|| format!("cannot create the output folder {}", folder.display()))?;
    for s in shafts {
        let mut solids = Vec::new();
        for p in &s.parts {
            let Some(b) = designed[p.passing]
                .as_ref()
                .and_then(|a| a.first.built.as_ref())
            else {
                continue;
            };
            solids.push((layout::body_frame_solid(&b.part)?, p.bottom));
        }
        let mut bytes = Vec::new();
        export::stl::write(&layout::assembly(&solids), &mut bytes)?;
        write(&folder.join(format!("{}.stl", s.joint)), &bytes)?;
    }
    Ok(())
}

fn report(
    robot: &Robot,
    designed: &[Option<PairAnalysis>],
    shafts: &[robot::Shaft],
    c: &robot::Coupling,
    angles: &[robot::CouplingAngles],
) -> anyhow::Result<Vec<u8>> {
    let passings: Vec<serde_json::Value> = robot
        .passings
        .iter()
        .zip(designed)
        .map(|(p, a)| {
            serde_json::json!({
                "joint": robot.joints[p.joint].name,
                "cable": robot.cable_name(p.cable),
                "spec": p.spec_file.0,
                "search": matches!(p.source, PassingSource::Search(_)),
                "folder": robot.passing_name(p),
                "passed": a.as_ref().is_some_and(|a| a.passed()),
                "e_peak": a.as_ref().map(|a| a.first.validation.rotation.peak.error),
                "partner_e_peak": a.as_ref().map(|a| a.partner.peak.error),
            })
        })
        .collect();
    let value = serde_json::json!({
        "robot": robot.name,
        "joints": robot.joints.iter().map(|j| serde_json::json!({
            "name": j.name,
            "pulley_radius": j.pulley_radius,
            "range_deg": j.range.to_degrees(),
        })).collect::<Vec<_>>(),
        "passings": passings,
        "shafts": shafts,
        "coupling": c,
        "coupling_angles": angles,
    });
    let mut bytes = serde_json::to_vec_pretty(&value)?;
    bytes.push(b'\n');
    Ok(bytes)
}

fn write(file: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    export::write_atomic(file, bytes)
        .with_context(|| format!("cannot write {}", file.display()))?;
    eprintln!("wrote {}", file.display());
    Ok(())
}
