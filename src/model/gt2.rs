//! The GT2 (2 mm pitch) timing belt's dimensions: one source for the spec's bore check and for
//! the hub that `part::gt2` draws.

use std::f64::consts::PI;

/// Belt pitch (mm).
pub const PITCH: f64 = 2.0;
/// Distance of the belt's pitch line outside the pulley's outside circle (mm).
pub const PITCH_LINE_OFFSET: f64 = 0.254;
/// Depth of a groove below the outside circle (mm).
pub const GROOVE_DEPTH: f64 = 0.75;

/// Pitch radius of a hub with `teeth` teeth: teeth·PITCH/(2π) (mm), where the belt's slack is
/// measured.
pub fn pitch_radius(teeth: u32) -> f64 {
    teeth as f64 * PITCH / (2.0 * PI)
}

/// Root diameter of a hub with `teeth` teeth: pitch diameter teeth·PITCH/π, less twice the pitch
/// line offset (the outside diameter), less twice the groove depth.
pub fn root_diameter(teeth: u32) -> f64 {
    teeth as f64 * PITCH / PI - 2.0 * PITCH_LINE_OFFSET - 2.0 * GROOVE_DEPTH
}

#[cfg(test)]
mod tests {
    #[test]
    fn root_diameter_of_a_20_tooth_hub() {
        // 20 teeth: PD = 40/π = 12.7324 mm, OD = PD − 0.508, root = OD − 1.5.
        let root = super::root_diameter(20);
        assert!((root - (40.0 / std::f64::consts::PI - 0.508 - 1.5)).abs() < 1e-12);
    }
}
