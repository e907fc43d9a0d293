//! The staged search of configs/paper-search.yaml reproduces every figure of the paper's
//! section 3.1 (docs/method.md "Reference figures"), gives the same bytes with one thread and
//! with four, and goes past the grid (refinement, Pareto front).

use crate::common::assert_near;
use pulleygen::export::csv as table;
use pulleygen::search::{
    self, Keep, Metric, Param, ParamSet, SearchSpec, StageResult, pareto, refine, stage,
};
use pulleygen::spec::{self, emit};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn config(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(name)
}

fn paper_spec() -> &'static SearchSpec {
    static SPEC: OnceLock<SearchSpec> = OnceLock::new();
    SPEC.get_or_init(|| search::spec::load(&config("paper-search.yaml")).expect("valid"))
}

/// Threads of the pool the shared stages run on: more than one whatever the machine has, so
/// that the thread-count test compares a parallel run with a serial one.
const THREADS: usize = 4;

/// The three stages, run once on a pool of `THREADS` threads and shared by the tests.
fn paper_stages() -> &'static [StageResult] {
    static STAGES: OnceLock<Vec<StageResult>> = OnceLock::new();
    STAGES.get_or_init(|| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(THREADS)
            .build()
            .expect("pool");
        pool.install(|| {
            assert_eq!(rayon::current_num_threads(), THREADS);
            stage::run_all(paper_spec(), &()).expect("runs")
        })
    })
}

fn assert_range(stage: &StageResult, p: Param, min: f64, max: f64) {
    let r = stage.ranges.expect("kept some")[p.index()];
    assert_eq!(
        (r.min, r.max),
        (min, max),
        "{} range passed on by stage {}",
        p.name(),
        stage.name
    );
}

#[test]
fn grid_sizes_and_stage_1_satisfied_count() {
    let stages = paper_stages();
    let sizes: Vec<usize> = stages.iter().map(|s| s.sets.len()).collect();
    assert_eq!(sizes, vec![27_720, 32_175, 8_640]);
    assert_eq!(stages[0].satisfied, 13_874);
}

#[test]
fn ranges_passed_on_are_tables_2_and_3() {
    let stages = paper_stages();
    let (s1, s2) = (&stages[0], &stages[1]);
    assert_range(s1, Param::Fy, 0.0, 8.0);
    assert_range(s1, Param::Fx, -65.0, -45.0);
    assert_range(s1, Param::Ey, -30.0, -10.0);
    assert_range(s1, Param::LOc, 34.0, 40.0);
    assert_range(s1, Param::Dc, -0.15, -0.05);
    assert_range(s2, Param::Fy, 0.0, 8.0);
    assert_range(s2, Param::Fx, -65.0, -45.0);
    assert_range(s2, Param::Ey, -30.0, -15.0);
    assert_range(s2, Param::LOc, 34.5, 40.0);
    assert_range(s2, Param::Dc, -0.11, -0.08);
    assert_eq!(s2.kept.len(), 50);
}

#[test]
fn the_optimum_is_the_papers() {
    let best = paper_stages()[2].best().expect("a best set");
    assert!(best.satisfied());
    let expected = ParamSet([-45.0, 2.0, 36.0, -20.0, 36.0, -0.09, 13.0, 90.0]);
    assert_eq!(best.set, expected);
    // docs/method.md "Reference figures": the paper's optimum at N = 450.
    assert_near!(best.errors.e_peak, 0.113497387, 1e-6);
}

#[test]
fn best_yaml_is_a_spec_that_loads_as_the_optimum() {
    let s = paper_spec();
    let best = paper_stages()[2].best().expect("a best set");
    let best_spec = search::spec_of(s, &best.set, 450, "-best");
    let text = emit::to_yaml(&best_spec, "test");
    let dir = tempfile::tempdir().expect("tmp");
    let file = dir.path().join("best.yaml");
    std::fs::write(&file, &text).expect("write");
    let loaded = spec::load(&file).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(loaded, best_spec);
    assert_eq!(loaded.name, "paper-search-best");
    assert!(!loaded.e_x_given, "Ex follows l_oc: {text}");
    let optimal = spec::load(&config("optimal.yaml")).expect("optimal");
    assert_eq!(loaded.design, optimal.design);
    assert_eq!(loaded.solver, optimal.solver);
}

/// One thread against `THREADS` (explicit pools, so the comparison holds on a one-core machine).
#[test]
fn csv_bytes_do_not_depend_on_the_thread_count() {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    let serial = pool.install(|| {
        assert_eq!(rayon::current_num_threads(), 1);
        stage::run_all(paper_spec(), &()).expect("runs")
    });
    let parallel = paper_stages();
    for (a, b) in serial.iter().zip(parallel) {
        let (ta, tb) = (table::stage_bytes(a), table::stage_bytes(b));
        assert!(ta == tb, "stage {}: tables differ", a.name);
        assert_eq!(a.kept, b.kept);
    }
}

#[test]
fn stage_tables_are_sorted_with_the_documented_columns() {
    let bytes = table::stage_bytes(&paper_stages()[0]);
    let text = std::str::from_utf8(&bytes).expect("utf8");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("fx,fy,ex,ey,l_oc,dc,r1,status,failure_step,failure_reason,e_max_eq21,e_peak,e_final")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 27_720);
    assert!(rows.iter().all(|r| r.len() == 13));
    let satisfied = rows.iter().filter(|r| r[7] == "satisfied").count();
    assert_eq!(satisfied, 13_874);
    // A solved set has no failure step; its reason is empty unless it was checked for being
    // made and cannot be (search::make), which the stage's `unmade` lists.
    assert!(
        rows.iter()
            .all(|r| (r[7] == "satisfied") == r[8].is_empty())
    );
    let not_made = rows
        .iter()
        .filter(|r| r[7] == "satisfied" && !r[9].is_empty())
        .inspect(|r| assert!(r[9] == "invalid" || r[9] == "unbuildable", "{r:?}"))
        .count();
    assert_eq!(not_made, paper_stages()[0].unmade.len());
    let tuple =
        |r: &Vec<&str>| -> Vec<f64> { r[..7].iter().map(|v| v.parse().expect("number")).collect() };
    assert!(rows.windows(2).all(|w| tuple(&w[0]) < tuple(&w[1])));
    // The optimum's row prints as written in the paper.
    let s3 = table::stage_bytes(&paper_stages()[2]);
    let s3 = std::str::from_utf8(&s3).expect("utf8");
    assert!(
        s3.contains("\n-45,2,36,-20,36,-0.09,13,satisfied,,,0.113497387,0.113497387,"),
        "optimum row"
    );
}

#[test]
fn refinement_goes_below_the_grid_inside_the_last_ranges() {
    let s = paper_spec();
    let stages = paper_stages();
    let last = &stages[2];
    let options = s.refine.expect("the paper spec asks for it");
    let r = refine::refine(s, &s.stages[2], last, &options, &()).expect("refines");
    assert_eq!(r.metric, Metric::EPeak);
    assert!(r.best.satisfied());
    assert!(r.improvement() >= 0.0, "improvement {}", r.improvement());
    assert_eq!(r.grid_best.set, last.best().expect("best").set);
    for f in &r.free {
        let v = r.best.set.get(f.param);
        assert!(
            (f.min..=f.max).contains(&v),
            "{} = {v} outside {}..{}",
            f.param.name(),
            f.min,
            f.max
        );
    }
    assert_eq!(r.best.set.get(Param::Ex), r.best.set.get(Param::LOc));
    // The refined set solves to what the refinement says.
    let check = pulleygen::search::evaluate::evaluate_set(
        &r.best.set,
        &s.base.design,
        &pulleygen::SolverOptions {
            steps: 450,
            ..s.base.solver
        },
        &pulleygen::check::Limits::from_part(&s.base.part),
    );
    assert_eq!(check, r.best);
}

#[test]
fn pareto_front_is_non_dominated_and_holds_the_least_error() {
    let s = paper_spec();
    let p = s.pareto.expect("the paper spec asks for it");
    let front = pareto::front(s, paper_stages(), &p, &()).expect("front");
    assert!(!front.front.is_empty());
    let obj: Vec<[f64; 3]> = front.points.iter().map(|q| q.objectives()).collect();
    for &i in &front.front {
        let dominated = obj.iter().any(|o| {
            o.iter().zip(&obj[i]).all(|(a, b)| a <= b) && o.iter().zip(&obj[i]).any(|(a, b)| a < b)
        });
        assert!(!dominated, "front point {i} is dominated");
    }
    let least = (0..obj.len())
        .min_by(|&a, &b| obj[a][0].total_cmp(&obj[b][0]))
        .expect("points");
    assert_eq!(front.front[0], least);
    // Every candidate keeps the stage's parameter bound Ey ≥ −30.
    assert!(front.points.iter().all(|q| q.set.get(Param::Ey) >= -30.0));
    let mut csv = Vec::new();
    table::write_pareto(&front, &mut csv).expect("csv");
    let text = String::from_utf8(csv).expect("utf8");
    assert_eq!(text.lines().count(), front.front.len() + 1);
}

#[test]
fn every_search_config_loads() {
    let mut n = 0;
    for entry in std::fs::read_dir(config("")).expect("configs/").flatten() {
        let path = entry.path();
        let name = path.to_string_lossy().into_owned();
        if name.ends_with(".yaml") && name.contains("search") {
            search::spec::load(&path).unwrap_or_else(|e| panic!("{e}"));
            n += 1;
        }
    }
    assert!(n >= 2);
}

#[test]
fn the_paper_spec_states_the_papers_stages() {
    let s = paper_spec();
    assert_eq!(s.stages.len(), 3);
    let steps: Vec<usize> = s.stages.iter().map(|st| st.steps).collect();
    assert_eq!(steps, vec![90, 90, 450]);
    assert_eq!(s.stages[0].keep, Keep::All);
    assert_eq!(s.stages[1].keep, Keep::Best(50));
    let ranks: Vec<Metric> = s.stages.iter().map(|st| st.rank).collect();
    assert_eq!(
        ranks,
        vec![Metric::EMaxEq21, Metric::EMaxEq21, Metric::EPeak]
    );
    assert_eq!(s.stages[0].filter.abs_below, vec![(Metric::EMaxEq21, 0.1)]);
}

/// Envelope sets are validated against the base spec's part: with pin F at (−40, 0), l_oc 39,
/// dc −0.05, Ey −40 (a good point-pin design of envelope-search's grid) pin F clears the turning
/// pulley by 1.0 mm, enough for a point pin but not for a 3 mm post.
#[test]
fn envelope_sets_are_validated_with_the_spec_part() {
    use pulleygen::search::evaluate::SetFailureReason;
    let mut optimum = spec::load(&config("envelope-optimal.yaml")).expect("loads");
    optimum.design.f = pulleygen::geom::Point2::new(-40.0, 0.0);
    optimum.design.e = pulleygen::geom::Point2::new(39.0, -40.0);
    optimum.design.l_oc = 39.0;
    optimum.design.dc = -0.05;
    let set = ParamSet::of_design(&optimum.design);
    let evaluate = |post_diameter: f64| {
        let mut base = optimum.design;
        if post_diameter > 0.0 {
            base.guides.f = Some(pulleygen::model::guide::Guide {
                diameter: post_diameter,
                wrap_radius: 0.5 * (post_diameter + optimum.part.cable_diameter),
                sense: pulleygen::model::guide::Sense::Ccw,
                travel: 0.0,
            });
        }
        pulleygen::search::evaluate::evaluate_set(
            &set,
            &base,
            &optimum.solver,
            &pulleygen::check::Limits::from_part(&optimum.part),
        )
    };
    let point = evaluate(0.0);
    assert!(point.satisfied(), "{point:?}");
    // No independent figure exists for this set: the search's e_peak must be the rotation check
    // of the same design (check::run) and meet the envelope method's goal, |e_peak| ≤ 0.01 mm
    // (docs/method.md#envelope-method).
    let p = pulleygen::profile::solve(&optimum.design, &optimum.solver);
    let checked = pulleygen::check::run(
        &p,
        &pulleygen::profile::outline::close(&p),
        &pulleygen::check::Limits::from_part(&optimum.part),
    );
    let e = checked.rotation.peak.error;
    assert_near!(point.errors.e_peak, e, 1e-12);
    assert!(e.abs() <= 0.01, "{e}");
    let thick = evaluate(3.0);
    assert_eq!(
        thick.failure.map(|f| f.reason),
        Some(SetFailureReason::Invalid)
    );
}
