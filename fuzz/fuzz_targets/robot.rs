//! Robot spec text → `robot::spec::parse`: loading never panics, and a robot it accepts is one
//! the run can write: every name that becomes a path obeys the name rule, every passing passes
//! a joint below the one its cable drives, and the radii and ranges are finite and positive.
//! Passing specs are read from configs/ (the text is read as configs/fuzz-robot.yaml), so the
//! arm3 passings resolve.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let file = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/fuzz-robot.yaml"));
    let Ok(robot) = pulleygen::robot::spec::parse(text, file) else {
        return;
    };
    assert!(pulleygen::spec::is_path_name(&robot.name), "{:?}", robot.name);
    for j in &robot.joints {
        assert!(pulleygen::spec::is_path_name(&j.name), "{:?}", j.name);
        assert!(j.pulley_radius.is_finite() && j.pulley_radius > 0.0, "{j:?}");
        assert!(j.range.is_finite() && j.range > 0.0, "{j:?}");
    }
    for p in &robot.passings {
        let driven = robot.cables[p.cable];
        assert!(driven > 0 && p.joint < driven, "passing {} of cable {}", p.joint, p.cable);
        assert!(pulleygen::spec::is_path_name(&robot.passing_name(p)));
    }
});
