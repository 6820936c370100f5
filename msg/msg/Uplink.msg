# Node -> channel: the answer closing a step, on /v2x/uplink. The channel applies the
# answers of one instant in node-id order, and within one answer the lists in the
# order below.
uint8 KIND_HELLO=0
uint8 KIND_ANSWER=1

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
# The node's next own event (a beacon, a timer, a game update).
builtin_interfaces/Time next_event
# Whether a reception can make the node submit at once (RSUs: yes; vehicles: no).
bool reactive
Kinematics[] kinematics
uint64[] cancel_tx
TxRequest[] tx
Generated[] generated
NodeState[] states
