# A decoded frame at one receiver. Only decoded frames are delivered.

# Per-receiver delivery index, from 0, shared with TxEvent.index: the order of events.
uint64 index
# Simulated instant of the end of the frame (decode).
builtin_interfaces/Time stamp
# Receiver node id.
uint32 receiver
Frame frame
# Received power [dBm].
float64 rx_power_dbm
# Minimum SINR over the frame [dB].
float64 sinr_db
# Transmitter-receiver distance at the start of the frame [m].
float64 distance_m
# Line of sight on this link for this frame.
bool los
# The bytes of a KIND_PAYLOAD frame; of a beacon or relay with beacons.format = "cam",
# its CAM as a GeoNetworking packet (GN + BTP-B + CAM); empty with fixed beacons.
uint8[] payload
