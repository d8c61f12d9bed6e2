# Multi-stage image: build with the project's own install script, run from a slim image.
FROM debian:12 AS build
WORKDIR /src
COPY scripts/install-deps scripts/install-deps
RUN bash scripts/install-deps
COPY . .
RUN scripts/build release -DSHERLOCK_BUILD_TESTS=OFF -DSHERLOCK_BUILD_BENCHMARKS=OFF \
 && cmake --install build --prefix /opt/sherlock

FROM debian:12-slim AS runtime
COPY scripts/install-deps /tmp/install-deps
RUN bash /tmp/install-deps --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps
COPY --from=build /opt/sherlock /opt/sherlock
COPY config /opt/sherlock/share/sherlock/config
ENV PATH=/opt/sherlock/bin:$PATH SHERLOCK_CONFIG_DIR=/opt/sherlock/share/sherlock/config
ENTRYPOINT ["sherlock"]
