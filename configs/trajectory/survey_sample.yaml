# A short survey for the main job (tools/main-job.sh): two stops of each surface class (a seeded
# subset), 30 profiles a stop. Keys not given here keep the loader's built-in defaults, which
# are configs/trajectory/default.yaml's values (tools/config/trajectory_config.cpp).
mode: survey
survey:
  targets:
    max_per_class: 2
