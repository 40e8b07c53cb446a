# The simulator as a robot on the network (`mba sim`): the other end of
# bridge's NetworkRobot, above the scenario's simulator and net.
mba_add_module(NAME sim_node DEPENDS scenario net core LIBS fmt::fmt)
