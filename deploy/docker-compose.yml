# The simulated MagFloor (deploy/config/magfloor-camera.textproto), one container per service, as
# deploy/README.md describes. Build the image first: docker build -f docker/Dockerfile -t magfloor:latest .
#   docker compose -f deploy/docker-compose.yml up
# DDS runs over UDP between containers (profile magfloor_lan: no shared memory across hosts) on the compose
# network; the plant simulator shares the camera gateway's network namespace, so that its Vicon datagrams reach the
# gateway on 127.0.0.1 as the installation says (a real Vicon PC sends to the gateway's address instead).
# Checked by the test suite (tests/deploy): `docker-compose config` accepts it, and its amplifiers are the
# installation's sections.
version: "3.8"

x-magfloor: &magfloor
  image: magfloor:latest
  restart: on-failure
  stop_grace_period: 5s
  environment: &environment
    MAGFLOOR_INSTALLATION: ${MAGFLOOR_INSTALLATION:-magfloor-camera}
    MAGFLOOR_DOMAIN: ${MAGFLOOR_DOMAIN:-0}
    MAGFLOOR_DDS_PROFILE: magfloor_lan
  # SCHED_FIFO for the 1 kHz loops where the engine allows it; refused quietly otherwise.
  cap_add: [SYS_NICE, IPC_LOCK]
  ulimits:
    rtprio: 95
    memlock: -1
  networks: [floor]

services:
  supervisor:
    <<: *magfloor
    command: ["magfloor-supervisor", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^supervisor +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  camera-gw:
    <<: *magfloor
    command: ["magfloor-camera-gw", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^camera-gw +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  sim:
    image: magfloor:latest
    restart: on-failure
    stop_grace_period: 5s
    environment: *environment
    network_mode: "service:camera-gw"  # the Vicon datagrams go to 127.0.0.1, as the installation says
    depends_on: [camera-gw]
    command: ["magfloor-sim", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^sim +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-0:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "0", "--instance", "amplifier/0", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/0 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-1:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "1", "--instance", "amplifier/1", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/1 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-2:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "2", "--instance", "amplifier/2", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/2 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-3:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "3", "--instance", "amplifier/3", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/3 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-4:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "4", "--instance", "amplifier/4", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/4 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-5:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "5", "--instance", "amplifier/5", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/5 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-6:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "6", "--instance", "amplifier/6", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/6 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  amplifier-7:
    <<: *magfloor
    command: ["magfloor-amplifier", "--section", "7", "--instance", "amplifier/7", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^amplifier/7 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  pose-fusion:
    <<: *magfloor
    command: ["magfloor-pose-fusion", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^pose-fusion +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  controller-0:
    <<: *magfloor
    command: ["magfloor-controller", "--mover", "0", "--instance", "controller/0", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^controller/0 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s
  planner-0:
    <<: *magfloor
    command: ["magfloor-planner", "--mover", "0", "--instance", "planner/0", "--installation", "${MAGFLOOR_INSTALLATION:-magfloor-camera}", "--domain", "${MAGFLOOR_DOMAIN:-0}", "--dds-profile", "magfloor_lan"]
    healthcheck:
      test: ["CMD-SHELL", "magfloorctl services --domain $$MAGFLOOR_DOMAIN --timeout 3 | grep -Eiq '^planner/0 +(active|configured)'"]
      interval: 10s
      timeout: 8s
      retries: 3
      start_period: 20s

networks:
  floor:
    driver: bridge
    internal: true  # nothing leaves the simulated floor
