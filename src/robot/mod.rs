//! A whole cable-driven robot from one spec: every passing's pulley pair, the shafts they share
//! and the robot's coupling.
//!
//! `spec` reads the robot file (joints base → tip, the cable pairs and the joint each drives,
//! one passing per joint a cable passes, each naming a pulley or search spec); `layout` places
//! the parts on each joint's shaft and finds collisions; `coupling` gives the coupling matrices
//! before and after compensation and the predicted coupling angles; `drawing` the robot's
//! sheet. The command (`pulleygen robot`) designs and builds each passing as a pair (`jobs::robot`).

pub mod coupling;
pub mod layout;
pub mod spec;

pub use coupling::{Coupling, CouplingAngles};
pub use layout::{Collision, Shaft};
pub use spec::{Passing, PassingSource, Robot};
