# An input of an external vehicle's stack the node applied at the step it answers,
# carried in Uplink.inputs for the channel's record (external_inputs.jsonl).
uint8 KIND_POSE=0
uint8 KIND_PAYLOAD=1
uint8 KIND_REFUSED=2

# KIND_POSE, KIND_PAYLOAD or KIND_REFUSED.
uint8 kind
# KIND_POSE: position in area coordinates [m] (z = 0).
geometry_msgs/Point position
# KIND_POSE: velocity in area coordinates [m/s] (z = 0).
geometry_msgs/Vector3 velocity
# KIND_PAYLOAD: the bytes.
uint8[] payload
# KIND_PAYLOAD: size on air [bytes].
uint32 air_bytes
# KIND_PAYLOAD: the node dropped it (its queue was full).
bool dropped
# KIND_REFUSED: why the emulator refused samples of the stack since the previous poll
# instant: 0 pose from a second writer, 1 pose in another frame, 2 pose stamped
# backwards, 3 implausible pose, 4 malformed pose, 5 payload from a second writer,
# 6 payload refused, 7 payload over the queue.
uint8 reason
# KIND_REFUSED: how many samples [samples].
uint32 samples
