# A transmit request: the frame and how to access the medium. Replaces a request of
# the same node that is not yet on air.

# Node-chosen id, echoed in TxEvent.
uint64 req_id
Frame frame
# Transmit power [dBm].
float64 tx_power_dbm
# Arbitration inter-frame space [ns].
uint64 aifs_ns
# Backoff, counted down by the channel while the medium is idle [slots].
uint32 backoff_slots
# Contention window the backoff was drawn from (uniform in [0, cw]): CW_min' for a
# first transmission, doubled for each retransmission [slots].
uint32 cw
# The bytes of a KIND_PAYLOAD frame, or of a CAM beacon or relay (beacons.format = "cam"):
# its GeoNetworking packet; empty otherwise.
uint8[] payload
# LTE-V2X (mac.kind = "cv2x-sps"): exactly one grant, the resource to transmit on (then
# aifs_ns, backoff_slots and cw are 0); empty for CSMA access.
SpsGrant[] sps
