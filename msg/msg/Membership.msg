# The channel refuses a node's announcement, on /v2x/membership (reliable, transient
# local): the node process that announced it prints the reason and exits.

# The run of the channel that refuses.
string run_id
# The node id announced.
uint32 node
# The GID of the writer whose announcement is refused (16 bytes): only that process
# reacts, not one that hosts the same id legitimately.
uint8[] writer
# Why: not in the scenario, already hosted by another process, or the run has started.
string reason
# Its tag: HMAC-SHA256 over the type, the writer's GID and this message with an empty
# tag, keyed per run from the run secret (16 bytes).
uint8[] auth
