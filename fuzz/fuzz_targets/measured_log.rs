//! Bench log text → `measured::log::parse`: reading never panics, never loops, and a log it
//! accepts holds only finite angles and lengths, each row with its line in the file.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // The paper's 90° range; the range only bounds the accepted joint angles.
    let Ok(run) = pulleygen::measured::log::parse(Path::new("fuzz.csv"), text, 90f64.to_radians())
    else {
        return;
    };
    let lines = text.lines().count();
    for s in &run.samples {
        assert!(s.joint.is_finite() && s.turn.is_finite(), "{s:?}");
        assert!(s.length.is_none_or(f64::is_finite), "{s:?}");
        assert!(s.upper.is_none_or(f64::is_finite), "{s:?}");
        assert!((1..=lines.max(1)).contains(&s.line), "{s:?} of {lines} lines");
    }
});
