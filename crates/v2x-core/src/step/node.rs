//! The node side of a step, the same on every transport: how a node machine takes the
//! deliveries it was owed, runs its late passive timers among them, acts at the step's
//! instant, and answers.

use super::Answer;
use crate::node::Node;
use crate::protocol::{Downlink, NodeMachine, Uplink};
use crate::time::SimTime;

/// Which step of the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepKind {
    /// The first, at t = 0: the node starts.
    Start,
    /// A step at an instant: the node acts then.
    Step,
    /// The end of the run: the node runs its passive timers before the end and takes its
    /// deliveries; it does not act at the end itself.
    End,
}

/// Step node `node` at `t`:
///
/// * [`StepKind::Start`]: `before_act` (an external vehicle's first pose), then start;
/// * otherwise: every passive timer due before `t` runs after the deliveries up to its
///   instant, then the rest of the deliveries are handled; at a [`StepKind::Step`],
///   `before_act` (an external vehicle's inputs of that instant), then the node's own
///   timers at `t`.
///
/// Returns its answer: its uplinks in canonical order and its [`crate::protocol::Ready`].
pub fn step_node(
    node: &mut Node,
    kind: StepKind,
    t: SimTime,
    deliveries: impl IntoIterator<Item = Downlink>,
    before_act: impl FnOnce(&mut Node, StepKind, SimTime),
) -> Answer {
    match kind {
        StepKind::Start => {
            before_act(node, kind, SimTime::ZERO);
            node.start(SimTime::ZERO);
        }
        StepKind::Step | StepKind::End => {
            let mut items = deliveries.into_iter().peekable();
            // Passive timers due before this instant, each after the deliveries up to it.
            while let Some(tp) = node.ready().next_passive.filter(|&tp| tp < t) {
                while let Some(d) = items.next_if(|d| d.time() <= tp) {
                    node.handle_downlink(&d);
                }
                node.handle_step(tp);
            }
            for d in items {
                node.handle_downlink(&d);
            }
            if kind == StepKind::Step {
                before_act(node, kind, t);
                node.handle_step(t);
            }
        }
    }
    let mut uplinks: Vec<Uplink> = std::iter::from_fn(|| node.poll_uplink()).collect();
    uplinks.sort_by_key(Uplink::canonical_rank);
    Answer { uplinks, ready: node.ready() }
}
