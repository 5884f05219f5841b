# docker-compose experiments (docs/deployment.md): one run of the env, the BS, UAVS replicas of the
# UAV and the collector, each in a container of the image scripts/docker-image.sh builds, on an
# internal network; the run directory goes to the named volume `runs` (/runs/RUN_ID).
#
#   scripts/docker-image.sh
#   docker-compose up                      # or: UAVS=5 RUN_ID=r5 docker-compose up --scale uav=5
#   docker-compose down -v                 # containers, network and volume
#
# For Debian's docker-compose 1.29: file format 3.8, nothing of compose v2. Settings come from
# .env (the defaults) or the environment; the entry point docker/role.sh checks them.
version: "3.8"

x-role: &role
  image: ${IMAGE:-skyweave:latest}
  entrypoint: ["/opt/skyweave/docker/role.sh"]
  networks: [skyweave]
  # CERTS: a folder of scripts/make-certs.sh on the host, read-only at /certs, for DDS Security;
  # empty: docker/no-certs (nothing in it) and no security.
  volumes: ["runs:/runs", "${CERTS:-./docker/no-certs}:/certs:ro"]
  # The discovery service starts first (its name must resolve); unused, it exits at once.
  depends_on: [discovery]
  environment: &settings
    UAVS: ${UAVS:?set UAVS, the number of UAVs, in .env}
    EPISODES: ${EPISODES:?set EPISODES in .env}
    RUN_ID: ${RUN_ID:?set RUN_ID in .env}
    CONFIG: ${CONFIG:?set CONFIG in .env}
    SETS: ${SETS:-}
    POLICY: ${POLICY:-hover}
    DISCOVERY_SERVER: ${DISCOVERY_SERVER:-}
    CERTS: ${CERTS:-}
    SPDLOG_LEVEL: ${SPDLOG_LEVEL:-info}

services:
  env:
    <<: *role
    command: ["env"]
  bs:
    <<: *role
    command: ["bs"]
  uav:
    <<: *role
    command: ["uav"]
    # Replica K flies UAV K (skyweave-uav --id auto reads K from its name skyweave_uav_K); the
    # replicas are UAVS, the number of UAVs every role expects, so the two cannot differ. With
    # --scale uav=N, N must equal UAVS: a replica beyond UAVS stops naming both.
    deploy:
      replicas: ${UAVS}
  collector:
    <<: *role
    command: ["collector"]
  # Fast DDS's discovery server (Debian's fast-discovery-server) when DISCOVERY_SERVER is
  # discovery:11811; with DISCOVERY_SERVER empty (simple discovery) it exits at once, doing nothing.
  discovery:
    image: ${IMAGE:-skyweave:latest}
    entrypoint: ["/opt/skyweave/docker/role.sh"]
    command: ["discovery"]
    networks: [skyweave]
    volumes: ["runs:/runs", "${CERTS:-./docker/no-certs}:/certs:ro"]
    environment: *settings

networks:
  skyweave:
    # No gateway, no route out: the roles talk to each other only.
    internal: true
    ipam:
      config:
        - subnet: 172.28.0.0/24

volumes:
  runs:
