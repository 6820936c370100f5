# Node -> channel: the answer closing a step, on /v2x/uplink. The channel applies the
# answers of one instant in node-id order, and within one answer the lists in the
# order below (inputs are only recorded).
uint8 KIND_HELLO=0
uint8 KIND_ANSWER=1
uint8 REACT_NONE=0
uint8 REACT_RELAYS_ONLY=1
uint8 REACT_ANY=2
uint8 REACT_BEACONS_ONLY=3
uint8 ON_TX_END_STEP=0
uint8 ON_TX_END_TIMER=1
uint8 ON_TX_END_NOTHING=2
uint8 ON_TX_END_STEP_IF_DELIVERIES=3

# The run the sender belongs to: the channel ignores uplinks of other runs.
string run_id
# Sender node id.
uint32 node
# The Downlink.seq answered (0 for hello).
uint64 seq
# KIND_HELLO or KIND_ANSWER.
uint8 kind
# The simulated instant answered.
builtin_interfaces/Time stamp
# Whether next_event is set.
bool has_next_event
# The node's next active event: a timer that may submit or move another active timer
# (beacon, retransmission, turn, rate game). Passive timers (state samples, the power
# game) the node runs itself, in order, before its next step.
builtin_interfaces/Time next_event
# Which receptions need the node's answer at once.
uint8 reactivity
# What the node does when its current transmission ends.
uint8 on_tx_end
# With ON_TX_END_TIMER: the timer it then starts, counted from the end [ns].
uint64 on_tx_end_timer_ns
# Its reactivity once that transmission has ended, if it is not stepped then.
uint8 reactivity_after_tx_end
# With ON_TX_END_TIMER: the timer is void if the node decodes an RSU relay of its own
# beacon timer_msg_id first (the implicit ACK).
bool timer_unless_relayed
uint32 timer_msg_id
# Downlinks the node dropped so far (foreign writer, another node's, out of order, a
# gap in delivery indices, undecodable).
uint32 forged_downlinks
# Anomalies that may have changed what the node did so far: a step with the seq of one
# it acted on but other content (one of them was forged). Non-zero taints the run.
uint32 anomalies
ExternalInput[] inputs
Kinematics[] kinematics
uint64[] cancel_tx
TxRequest[] tx
Generated[] generated
NodeState[] states
# Its tag: HMAC-SHA256 over the type, the writer's GID and this message with an empty
# tag, keyed per run from the run secret (16 bytes).
uint8[] auth
