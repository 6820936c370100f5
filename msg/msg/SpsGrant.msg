# An LTE-V2X sidelink resource (mac.kind = "cv2x-sps"): one 1 ms subframe, adjacent
# subchannels, and the reservation the transmission's SCI announces.

# Subframe index: the transmission occupies [subframe, subframe + 1) ms of simulated time.
uint64 subframe
# First subchannel.
uint16 subchannel
# Number of adjacent subchannels.
uint16 subchannels
# Reservation interval the SCI announces [ms].
uint16 rri_ms
