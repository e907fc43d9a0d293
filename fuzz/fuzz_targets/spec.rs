//! Spec text → load → solve: loading never panics; a loaded spec solves without panicking and a
//! satisfied result is finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(spec) = pulleygen::spec::parse(text, Path::new("fuzz.yaml")) else {
        return;
    };
    // Large N is valid but slow; the solver is linear in N, so small N covers the same code.
    let mut options = spec.solver;
    options.steps = options.steps.min(2000);
    let profile = pulleygen::profile::solve(&spec.design, &options);
    if profile.satisfied() {
        let e = profile.summary.errors;
        assert!(e.e_peak.is_finite() && e.e_final.is_finite(), "{spec:?}");
        assert!(profile.arc_ab.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
    }
});
