//! `pulleygen diff A B [--tol MM]`.

use super::Outcome;
use pulleygen::diff;
use std::path::Path;

pub fn run(a: &Path, b: &Path, tol: f64) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        tol.is_finite() && tol >= 0.0,
        "--tol {tol}: expected a tolerance ≥ 0 mm"
    );
    let d = diff::compare(a, b, tol)?;
    if d.within_tolerance() {
        println!("same within {tol} (largest difference {:.3e})", d.largest);
        Ok(Outcome::Success)
    } else {
        println!("{} and {} differ beyond {tol}:", a.display(), b.display());
        for line in &d.differences {
            println!("  {line}");
        }
        Ok(Outcome::Failure)
    }
}
