# The channel busy ratio a vehicle's radio measured over one DCC window (ETSI meter:
# its own transmission, or summed received power >= the CBR threshold). Sent to vehicles
# whose rate policy is a DCC one, at the window's end.

# Per-receiver delivery index, shared with TxEvent.index and RxFrame.index.
uint64 index
# End of the window (simulated time).
builtin_interfaces/Time stamp
# Busy fraction of the window, in [0, 1].
float64 cbr
