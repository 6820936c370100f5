# Position and velocity of a node from an instant on (piecewise-linear motion).

builtin_interfaces/Time stamp
# Position at stamp [m] (z = 0).
geometry_msgs/Point position
# Velocity [m/s] (z = 0).
geometry_msgs/Vector3 velocity
