# A vehicle generated a beacon (ground truth for the loss rate).

# Beacon sequence number.
uint32 msg_id
# Generation instant.
builtin_interfaces/Time gen_time
