# Clear air: no smoke (alpha = 0). Read by tools/config/smoke_config.cpp into SmokeOptions.
kind: clear   # clear | uniform | boxes | hot_layer
