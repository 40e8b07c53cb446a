# The run's bridges to the network: a robot on DDS, requests from
# `mba request`, the decision layer's broadcast (docs/ROS2.md).
mba_add_module(NAME bridge DEPENDS core trace motivations net geometry LIBS fmt::fmt nlohmann_json::nlohmann_json)
