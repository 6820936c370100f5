# A frame as it goes on air: a vehicle beacon, an RSU relay of one, an external
# vehicle's application payload, or a DENM of a scripted event.
uint8 KIND_BEACON=0
uint8 KIND_RELAY=1
uint8 KIND_PAYLOAD=2
uint8 KIND_DENM=3

# Node id of the transmitter (vehicles 0..V-1, RSUs V..V+K-1).
uint32 sender
# KIND_BEACON, KIND_RELAY, KIND_PAYLOAD or KIND_DENM.
uint8 kind
# Node id of the vehicle whose beacon this is.
uint32 origin
# The origin's beacon sequence number.
uint32 msg_id
# Simulated instant the origin generated the beacon.
builtin_interfaces/Time gen_time
# 0 for a first transmission, k for the k-th retransmission.
uint8 attempt
# Size on air [bytes]: the airtime is air_bytes * 8 / data rate + PHY overhead.
uint32 air_bytes
# Origin position at generation [m] (z = 0).
geometry_msgs/Point position
# Origin speed at generation [m/s].
float64 speed_mps
# Origin heading at generation, counter-clockwise from +x [rad].
float64 heading_rad
