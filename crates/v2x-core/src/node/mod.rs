//! Vehicle and RSU state machines: the upper MAC, relaying and both games.
//!
//! Pure and deterministic: inputs are [`Downlink`]s and the current [`SimTime`],
//! outputs are [`Uplink`]s; each machine reports when it next needs to run.

pub mod cam;
pub mod denm;
mod rsu;
mod vehicle;

pub use rsu::Rsu;
pub use vehicle::Vehicle;

use crate::protocol::{Downlink, NodeId, NodeMachine, Ready, Uplink};
use crate::scenario::Scenario;
use crate::time::SimTime;
use std::sync::Arc;

/// Either kind of node, for drivers that hold them in one list.
#[derive(Debug)]
pub enum Node {
    /// A vehicle.
    Vehicle(Box<Vehicle>),
    /// An RSU.
    Rsu(Box<Rsu>),
}

impl Node {
    /// The vehicle, if this node is one.
    pub fn vehicle_mut(&mut self) -> Option<&mut Vehicle> {
        match self {
            Node::Vehicle(v) => Some(v),
            Node::Rsu(_) => None,
        }
    }

    /// Build node `id` of the scenario.
    pub fn new(id: NodeId, sc: &Arc<Scenario>) -> Node {
        if id < sc.vehicles {
            Node::Vehicle(Box::new(Vehicle::new(id, sc.clone())))
        } else {
            Node::Rsu(Box::new(Rsu::new(id, sc.clone())))
        }
    }
}

macro_rules! dispatch {
    ($self:ident, $n:ident => $e:expr) => {
        match $self {
            Node::Vehicle($n) => $e,
            Node::Rsu($n) => $e,
        }
    };
}

impl NodeMachine for Node {
    fn id(&self) -> NodeId {
        dispatch!(self, n => n.id())
    }
    fn start(&mut self, now: SimTime) {
        dispatch!(self, n => n.start(now));
    }
    fn handle_downlink(&mut self, d: &Downlink) {
        dispatch!(self, n => n.handle_downlink(d));
    }
    fn handle_step(&mut self, now: SimTime) {
        dispatch!(self, n => n.handle_step(now));
    }
    fn poll_uplink(&mut self) -> Option<Uplink> {
        dispatch!(self, n => n.poll_uplink())
    }
    fn ready(&self) -> Ready {
        dispatch!(self, n => n.ready())
    }
}
