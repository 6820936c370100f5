# An LTE-V2X transmission of another node as a vehicle's radio sensed it: sent to
# vehicles with mac.kind = "cv2x-sps" for every transmission received at or above the
# sensing floor (10 dB under the noise of its band), decoded or not.

# Per-receiver delivery index, shared with TxEvent.index and RxFrame.index.
uint64 index
# End of the subframe (simulated time).
builtin_interfaces/Time stamp
# The transmitter's node id.
uint32 sender
# Its resource and announced reservation (as its SCI gives them).
SpsGrant grant
# Received power over the transmission's subchannels [dBm].
float64 rx_power_dbm
# Whether the SCI was decoded.
bool sci_decoded
