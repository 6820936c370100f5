# A UDP packet, as the udp_msgs package of ROS 2 defines it (the same fields in the same
# order, so that its type name and hash match): what etsi_its_messages' conversion node
# exchanges with a V2X radio. v2x-emu publishes the CAMs and DENMs a vehicle decoded on
# /v2x/<id>/udp/rx and sends what a stack publishes on /v2x/<id>/udp/tx.
std_msgs/Header header
# The sender's address (v2x-emu: its MAC address, 02:00:<node id>).
string address
# The sender's port (v2x-emu: the BTP destination port, 2001 CAM, 2002 DENM).
uint16 src_port
# The bytes (v2x-emu: BTP header and facilities PDU in UPER, or the PDU alone).
uint8[] data
