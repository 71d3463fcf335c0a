//! The lockstep software-in-the-loop run: the plant side ([`plant`], [`ship`]), the autopilot
//! sides ([`side`], [`peer`]), the loop ([`run`]), the set-up of one run ([`session`]) and many
//! runs in parallel ([`sweep`]).

pub mod ais;
pub mod audit;
pub mod generated;
pub mod link_loss;
pub mod nmea_node;
pub mod nmea_route;
pub mod nmea_sensors;
pub mod nmea_side;
pub mod own_ship;
pub mod peer;
pub mod plant;
pub mod run;
pub mod sensors;
pub mod session;
pub mod ship;
pub mod side;
pub mod streams;
pub mod sweep;

pub use plant::Plant;
pub use run::{InitialOrders, LoopError, run_loop};
pub use sensors::{SensorModel, measurement};
pub use session::{
    RunError, Session, build_plant, build_plant_with_ship, run_scenario, run_scenario_over,
    run_scenario_with_ship,
};
pub use side::{AutopilotSide, InProcessSide, LinkSide, LocalPeer, SideError};
