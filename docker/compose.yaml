# sherlockd beside a client container. `docker compose -f docker/compose.yaml up --build` from the
# checkout; `docker compose -f docker/compose.yaml run --rm client sherlock query "(detect (an
# object))"` asks it. The two containers are on a bridge network and cannot share 127.0.0.1, so
# both use the unicast-peers DDS profile (config/dds/unicast-peers.xml): one interface, eth0,
# and the other container's name as the unicast peer. docker/README.md has the details.
name: sherlock
services:
  sherlockd:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: sherlock:latest
    command: ["sherlockd"]
    # The supervisor inside restarts a crashed or hung daemon; this restarts the container when
    # the supervisor itself goes (or the host reboots). A config error (exit 2) still restarts:
    # look at `docker compose logs sherlockd`.
    restart: unless-stopped
    environment:
      SHERLOCK_DDS_PROFILE: unicast-peers
      SHERLOCK_DDS_INTERFACE: eth0
      # Its own name: clients find the daemon (they list it) and it answers them by unicast,
      # so the daemon lists no client and any number of one-shot clients can come and go.
      SHERLOCK_DDS_PEER: sherlockd
      SHERLOCK_DAEMON_CONFIG: /etc/sherlock/sherlockd.yaml
      SHERLOCK_DDS_DOMAIN: "0"
    volumes:
      # The config folder (pipelines/, robots/, dds/, ...) and the daemon's own config, from the
      # checkout; point them at yours. Read-only: the daemon never writes them.
      - ../config:/opt/sherlock/share/sherlock/config:ro
      - ./sherlockd.yaml:/etc/sherlock/sherlockd.yaml:ro
      # Recordings and sample data for file sources (source: {type: pcd, path: /data/...}).
      - ${SHERLOCK_DATA:-../../shared/data}:/data:ro
      # The persisted belief state survives restarts and image upgrades.
      - sherlock-state:/var/lib/sherlock
    networks: [dds]
    stop_signal: SIGTERM
    stop_grace_period: 30s

  client:
    image: sherlock:latest
    depends_on: [sherlockd]
    command: ["sherlock", "status"]
    restart: "no"
    environment:
      SHERLOCK_DDS_PROFILE: unicast-peers
      SHERLOCK_DDS_INTERFACE: eth0
      SHERLOCK_DDS_PEER: sherlockd
      SHERLOCK_DDS_DOMAIN: "0"
    volumes:
      - ../config:/opt/sherlock/share/sherlock/config:ro
    networks: [dds]

networks:
  dds:
    driver: bridge

volumes:
  sherlock-state:
