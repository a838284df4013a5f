# One Debian 12 image for every MagFloor service, built from Debian packages only.
#   docker build -f docker/Dockerfile -t magfloor .
# Stage 1 builds and tests nothing (the test suite is ./magfloor test); stage 2 is the runtime: the binaries, the
# deploy/ files they read, the magnetics cache the plant simulator needs, and the runtime libraries.
FROM debian:12 AS build
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q && apt-get install -y -q --no-install-recommends \
      build-essential cmake ninja-build pkg-config git \
      libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless \
      libeigen3-dev libprotobuf-dev protobuf-compiler libspdlog-dev libfmt-dev \
      libcli11-dev nlohmann-json3-dev libreadline-dev libgtest-dev libgmock-dev libbenchmark-dev cyclonedds-dev \
    && rm -rf /var/lib/apt/lists/*
# The binaries find deploy/ under the source root they were built from: build where the runtime keeps it.
WORKDIR /opt/magfloor
COPY . /opt/magfloor
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
    && cmake --build build --target magfloor-supervisor magfloor-launch magfloor-sim magfloor-amplifier \
         magfloor-camera-gw magfloor-laser-gw magfloor-pose-fusion magfloor-controller magfloor-planner \
         magfloorctl magfloor-spy magfloor-recorder magfloor-magnetics \
    && MAGFLOOR_CACHE_DIR=/opt/magfloor/cache build/bin/magfloor-magnetics table

FROM debian:12-slim AS runtime
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q && apt-get install -y -q --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libprotobuf32 libspdlog1.10 libfmt9 libreadline8 libtinyxml2-9 \
      libfoonathan-memory0.7.2 fastdds-tools procps iproute2 \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --no-create-home --shell /usr/sbin/nologin magfloor
COPY --from=build /opt/magfloor/build/bin/ /usr/local/bin/
COPY --from=build /opt/magfloor/deploy/ /opt/magfloor/deploy/
COPY --from=build /opt/magfloor/cache/ /var/cache/magfloor/
ENV MAGFLOOR_QOS_FILE=/opt/magfloor/deploy/qos/magfloor_qos.xml \
    MAGFLOOR_CONFIG_DIR=/opt/magfloor/deploy/config \
    MAGFLOOR_TOPIC_TABLE=/opt/magfloor/deploy/topics.textproto \
    MAGFLOOR_CACHE_DIR=/var/cache/magfloor \
    MAGFLOOR_INSTALLATION=magfloor-camera \
    MAGFLOOR_DOMAIN=0
USER magfloor
# Every service takes --installation, --domain and --dds-profile; docker-compose.yml picks one per container.
CMD ["magfloor-spy", "help"]
