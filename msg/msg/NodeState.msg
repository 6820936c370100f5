# State of a vehicle or RSU (/v2x/<node>/state).

builtin_interfaces/Time stamp
# Node id.
uint32 node
# Position [m] (z = 0).
geometry_msgs/Point position
# Velocity [m/s].
geometry_msgs/Vector3 velocity
# Density estimate: distinct senders decoded in the last window [nodes].
uint32 n_est
# Minimum contention window in use [slots].
uint32 cw
# Beacon rate [Hz] (0 for RSUs).
float64 beacon_rate_hz
# Transmit power [dBm].
float64 tx_power_dbm
# Frames waiting for the channel [frames].
uint32 queue_len
# Frames dropped so far (superseded, overflow, aged, suppressed) [frames].
uint32 dropped
