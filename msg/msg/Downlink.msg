# Channel -> node: one step of the conservative time protocol, on /v2x/<node>/downlink.
# The node applies tx_events and rx merged by index, runs its timers due at stamp,
# and answers with an Uplink carrying the same seq.
uint8 KIND_START=0
uint8 KIND_STEP=1
uint8 KIND_END=2

# The run this step belongs to: a node ignores steps of other runs.
string run_id
# Addressee node id.
uint32 node
# Step sequence number of this node, from 1; a gap or repeat is detected.
uint64 seq
# KIND_START, KIND_STEP or KIND_END.
uint8 kind
# The simulated instant of this step.
builtin_interfaces/Time stamp
# The node's transmission events since its previous step.
TxEvent[] tx_events
# Frames the node decoded since its previous step.
RxFrame[] rx
# The vehicle's CBR measurements since its previous step (DCC rate policies only).
CbrSample[] cbr
# LTE-V2X transmissions the vehicle's radio sensed since its previous step (SPS only).
SensedTx[] sensed
# Its tag: HMAC-SHA256 over the type, the writer's GID and this message with an empty
# tag, keyed per run from the run secret (16 bytes).
uint8[] auth
