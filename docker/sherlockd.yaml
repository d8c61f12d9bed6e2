# sherlockd's config in the container image (and what docker/entrypoint.sh uses by default):
# the built-in breakfast scene through the continuous pipeline. Mount your own config folder on
# /opt/sherlock/share/sherlock/config (see docker/README.md) to change it. The belief state is
# persisted below $SHERLOCK_STATE_DIR (the entrypoint passes --persistence-dir).
source: {type: scene, scene: breakfast, cached_frames: 2}
pipeline: continuous
rate_hz: 2  # a small host stays responsive; a robot wants 10 (the daemon default)
queries: {workers: 2, max_queued: 64}
