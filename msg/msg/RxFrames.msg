# The frames a node decoded since the previous message: /v2x/<node>/rx.

# Simulated instant of the latest frame.
builtin_interfaces/Time stamp
# Receiver node id.
uint32 receiver
# Frames in decode order.
RxFrame[] frames
