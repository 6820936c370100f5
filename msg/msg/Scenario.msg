# The scenario of a run, published by its channel on /v2x/scenario (reliable,
# transient local): node processes (v2x-emu nodes) take it from here, so every process
# of a run runs the same scenario by construction.

# The run's id: every protocol message of the run carries it.
string run_id
# The emulator version of the channel; node processes refuse another version.
string version
# The complete, validated scenario as JSON, with the keys of `v2x-emu config`.
string config_json
# Vehicles in the scenario: nodes veh_0 .. veh_<vehicles-1>.
uint32 vehicles
# RSUs in the scenario: nodes rsu_0 .. rsu_<rsus-1>.
uint32 rsus
# On a SUMO trace (vehicles.mobility = "sumo-trace"): each trace vehicle's SUMO id, in
# node-id order (veh_0 first), and its first and last trace instants in simulated time
# [s]: a vehicle exists over [present_from_s, present_to_s]. Empty otherwise.
string[] sumo_ids
float64[] present_from_s
float64[] present_to_s
# Its tag: HMAC-SHA256 over the type, the writer's GID and this message with an empty
# tag, keyed per run from the run secret (16 bytes).
uint8[] auth
