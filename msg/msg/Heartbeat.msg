# A process of a run is alive, on /v2x/heartbeat every 200 ms of wall time: the
# channel names the nodes of a process whose heartbeat stopped; node processes leave
# when the channel's stops.
uint8 ROLE_CHANNEL=0
uint8 ROLE_NODES=1

# The run.
string run_id
# ROLE_CHANNEL or ROLE_NODES.
uint8 role
# The node ids the process hosts (empty for the channel).
uint32[] nodes
# From the channel: the run is over, node processes leave.
bool finished
# Its tag: HMAC-SHA256 over the type, the writer's GID and this message with an empty
# tag, keyed per run from the run secret (16 bytes).
uint8[] auth
