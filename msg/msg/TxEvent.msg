# One of the node's own transmissions went on air or ended (protocol).
uint8 EVENT_STARTED=0
uint8 EVENT_ENDED=1

# Per-receiver delivery index, shared with RxFrame.index.
uint64 index
# Simulated instant.
builtin_interfaces/Time stamp
# The node's request id.
uint64 req_id
# EVENT_STARTED or EVENT_ENDED.
uint8 event
