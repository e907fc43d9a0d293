//! The server's caps on the work one spec may ask for, tighter than the loader's ranges (which
//! are the CLI's: a command line runs one spec for the person who typed it, a server runs any
//! spec any client posts).
//!
//! Takes the raw spec (for the fields' lines and columns) and the validated `Spec`; gives the
//! spec back with what the answer-size check needs, or a `SpecError::Invalid` whose problems
//! name each field, its value and the cap, located as the loader locates its own problems (the
//! routes answer it with 422 in the spec error's shape, so the page marks it in the editor).
//!
//! The caps, and why no real design reaches them (docs/serve.md#caps): the configs use N = 450
//! and 480 and the default 1000 samples; a report grows by ≈ 1.8 KB a step and the budget costs
//! ≈ 2.4 µs a sample-step on one core, so the caps hold one request to about 30 CPU-s and the
//! largest answer (a STEP file at N = 2000 and the finest chord tolerance, 32 MB) under
//! `ANSWER_LIMIT`.

use crate::spec::raw::RawSpec;
use crate::spec::{Spec, SpecError, SpecLocation, SpecProblem};
use std::path::Path;

/// Most solver steps N (every route; the search's stages use at most `search::MAX_STEPS`).
pub const MAX_STEPS: usize = 2_000;
/// Most Monte Carlo samples of the tolerance budget.
pub const MAX_SAMPLES: usize = 20_000;
/// Most samples × steps: the budget's cost (each sample solves the design again at N).
pub const MAX_SAMPLE_STEPS: usize = 10_000_000;
/// Largest answer (bytes).
pub const ANSWER_LIMIT: usize = 64 << 20;

/// What the answer-size check needs of a spec: its steps and where they are written.
#[derive(Clone, Copy, Debug)]
pub struct AnswerCap {
    steps: usize,
    steps_at: Option<SpecLocation>,
}

/// `spec` if it is within the caps, else every cap it passes, located in `raw`.
pub fn check(raw: &RawSpec, spec: Spec, file: &Path) -> Result<(Spec, AnswerCap), SpecError> {
    let steps_at = SpecLocation::of(&raw.solver.steps.referenced);
    let samples_raw = raw.tolerances.as_ref().and_then(|t| t.samples.as_ref());
    let samples_at = samples_raw.and_then(|s| SpecLocation::of(&s.referenced));
    let (steps, samples) = (spec.solver.steps, spec.tolerances.samples);
    let mut problems = Vec::new();
    if steps > MAX_STEPS {
        problems.push(problem(
            "solver.steps",
            steps_at,
            steps,
            format!("at most {MAX_STEPS} steps on this server (`pulleygen serve`'s cap; the CLI takes more)"),
        ));
    }
    if samples > MAX_SAMPLES {
        problems.push(problem(
            "tolerances.samples",
            samples_at,
            samples,
            format!("at most {MAX_SAMPLES} samples on this server (`pulleygen serve`'s cap; the CLI takes more)"),
        ));
    } else if steps <= MAX_STEPS && samples * steps > MAX_SAMPLE_STEPS {
        let (path, at) = match samples_raw {
            Some(_) => ("tolerances.samples", samples_at),
            None => ("solver.steps", steps_at),
        };
        let most = MAX_SAMPLE_STEPS / steps;
        problems.push(problem(
            path,
            at,
            if samples_raw.is_some() {
                samples
            } else {
                steps
            },
            format!(
                "samples x steps at most {MAX_SAMPLE_STEPS} on this server (`pulleygen serve`'s \
                 cap on the budget's work; {samples} x {steps} is over it: at N = {steps} at most \
                 {most} samples)"
            ),
        ));
    }
    if problems.is_empty() {
        Ok((spec, AnswerCap { steps, steps_at }))
    } else {
        Err(SpecError::Invalid {
            file: file.to_path_buf(),
            problems,
        })
    }
}

/// `Ok` when an answer of `len` bytes is within `ANSWER_LIMIT`, else the problem, located at
/// the spec's steps (what the answer's size grows with).
pub fn answer(cap: &AnswerCap, len: usize, file: &Path) -> Result<(), SpecError> {
    if len <= ANSWER_LIMIT {
        return Ok(());
    }
    Err(SpecError::Invalid {
        file: file.to_path_buf(),
        problems: vec![problem(
            "solver.steps",
            cap.steps_at,
            cap.steps,
            format!(
                "an answer of at most {ANSWER_LIMIT} bytes on this server (this one has {len}: \
                 fewer steps or a coarser part.export.chord_tolerance make it smaller)"
            ),
        )],
    })
}

fn problem(
    path: &str,
    location: Option<SpecLocation>,
    value: usize,
    expected: String,
) -> SpecProblem {
    SpecProblem {
        path: path.to_string(),
        location,
        value: value.to_string(),
        expected,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::parse_yaml;

    const OPTIMAL: &str = include_str!("../../configs/optimal.yaml");

    fn capped(text: &str) -> Result<(Spec, AnswerCap), SpecError> {
        let file = Path::new("spec.yaml");
        let raw: RawSpec = parse_yaml(text, file).expect("yaml");
        let spec = crate::spec::from_raw(&raw, file).expect("valid");
        check(&raw, spec, file)
    }

    fn problems(text: &str) -> Vec<SpecProblem> {
        match capped(text) {
            Err(SpecError::Invalid { problems, .. }) => problems,
            other => panic!("not refused: {other:?}"),
        }
    }

    #[test]
    fn the_configs_are_within_the_caps() {
        assert!(capped(OPTIMAL).is_ok());
        let at_caps = OPTIMAL.replace("steps: 450", &format!("steps: {MAX_STEPS}"))
            + &format!(
                "tolerances: {{samples: {}}}\n",
                MAX_SAMPLE_STEPS / MAX_STEPS
            );
        assert!(capped(&at_caps).is_ok());
    }

    #[test]
    fn each_cap_names_the_field_its_value_the_cap_and_the_line() {
        let p = problems(&OPTIMAL.replace("steps: 450", "steps: 100000"));
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].path, "solver.steps");
        assert_eq!(p[0].value, "100000");
        assert!(p[0].expected.contains("at most 2000 steps"), "{}", p[0]);
        let line = OPTIMAL
            .lines()
            .position(|l| l.contains("steps: 450"))
            .expect("line");
        assert_eq!(p[0].location.map(|l| l.line), Some(line as u64 + 1));

        let p = problems(&format!("{OPTIMAL}tolerances: {{samples: 100000}}\n"));
        assert_eq!(
            (p[0].path.as_str(), p[0].value.as_str()),
            ("tolerances.samples", "100000")
        );
        assert!(p[0].expected.contains("at most 20000 samples"), "{}", p[0]);
        assert_eq!(
            p[0].location.map(|l| l.line),
            Some(OPTIMAL.lines().count() as u64 + 1)
        );

        // Each within its own cap, their product not: at N = 1000 at most 10 000 samples.
        let both = OPTIMAL.replace("steps: 450", "steps: 1000") + "tolerances: {samples: 15000}\n";
        let p = problems(&both);
        assert_eq!(p[0].path, "tolerances.samples");
        assert!(p[0].expected.contains("at most 10000 samples"), "{}", p[0]);
    }

    #[test]
    fn an_answer_over_the_limit_is_located_at_the_steps() {
        let (_, c) = capped(OPTIMAL).expect("within");
        assert!(answer(&c, ANSWER_LIMIT, Path::new("s.yaml")).is_ok());
        let e = answer(&c, ANSWER_LIMIT + 1, Path::new("s.yaml")).expect_err("over");
        let text = e.to_string();
        assert!(
            text.contains("solver.steps = 450") && text.contains("67108865"),
            "{text}"
        );
    }
}
