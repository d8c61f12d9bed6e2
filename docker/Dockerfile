# Multi-stage image: build with the project's own install script (the same one CI runs, so the
# tested path is the image's path), run from a slim image holding sherlockd, sherlock and the
# default config. docker/README.md explains the volumes, the DDS configs and the restart policy.
FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps scripts/install-deps
RUN bash scripts/install-deps
COPY . .
RUN scripts/build release -DSHERLOCK_BUILD_TESTS=OFF -DSHERLOCK_BUILD_BENCHMARKS=OFF \
 && cmake --install build --prefix /opt/sherlock

FROM debian:12-slim AS runtime
COPY scripts/install-deps /tmp/install-deps
RUN bash /tmp/install-deps --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps \
 && useradd --system --home-dir /var/lib/sherlock --create-home sherlock
COPY --from=build /opt/sherlock /opt/sherlock
COPY config /opt/sherlock/share/sherlock/config
COPY docker/sherlockd.yaml /opt/sherlock/share/sherlock/config/sherlockd.yaml
COPY docker/entrypoint.sh /opt/sherlock/bin/sherlock-entrypoint
ENV PATH=/opt/sherlock/bin:$PATH \
    SHERLOCK_CONFIG_DIR=/opt/sherlock/share/sherlock/config \
    SHERLOCK_STATE_DIR=/var/lib/sherlock \
    SHERLOCK_DATA_DIR=/data
USER sherlock
VOLUME ["/var/lib/sherlock"]
# `docker run IMAGE` starts the supervised daemon; `docker run IMAGE sherlock status` the CLI.
ENTRYPOINT ["sherlock-entrypoint"]
CMD ["sherlockd"]
