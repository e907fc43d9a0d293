//! The integration tests, one module per subject, built as one test binary (`--test it`) so
//! that the library and its dependencies are linked once. Run one subject with
//! `cargo test --release --test it golden::`. The fixtures stay beside this folder (tests/bad*,
//! tests/golden) and are found from `CARGO_MANIFEST_DIR`. proptest's default persistence keeps the
//! regressions of tests/it/x.rs in tests/proptest-regressions/x.txt (beside the folder that
//! holds this main.rs).

mod common;
mod part_support;
#[cfg(feature = "serve")]
mod serve_support;

mod built_headline;
mod cable_paths;
mod causes;
mod check;
mod concentric;
mod cut_files;
mod diff;
mod diff_cli;
mod docs_commands;
mod dxf_plates;
mod envelope;
mod envelope_props;
mod golden;
mod guides_cli;
mod guides_independent;
mod inputs;
mod labels;
mod laws;
mod margin;
mod measured;
mod measured_cli;
mod method_identity;
mod outputs;
mod outputs_finite;
mod pair;
mod part_configs;
mod pin_turn;
mod range_levers;
mod robot;
mod search;
mod search_cli;
#[cfg(feature = "serve")]
mod serve;
#[cfg(feature = "serve")]
mod serve_clock;
#[cfg(feature = "serve")]
mod serve_limits;
mod shop;
mod solver_props;
mod spool_build;
mod step;
mod step_bspline;
mod step_figures;
mod stl_print;
mod stl_solid;
mod tolerance;
