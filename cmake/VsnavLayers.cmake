# DESIGN.md's module order, the one place the build states it: vsnav_layer_<module> lists the vsnav
# modules that <module> may use (besides itself). vision, laser and control know only geometry; nothing
# in navigation knows sim; sim knows only geometry.
set(vsnav_layer_geometry "")
set(vsnav_layer_vision geometry)
set(vsnav_layer_laser geometry)
set(vsnav_layer_control geometry)
set(vsnav_layer_navigation geometry vision laser control)
set(vsnav_layer_sim geometry)
set(vsnav_layer_report geometry vision laser control navigation sim)
set(vsnav_layer_experiments geometry vision laser control navigation sim report)
set(vsnav_layers geometry vision laser control navigation sim report experiments)
