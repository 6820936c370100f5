# v2x-emu as a container image: a multi-stage build from standard base images.
#
#   docker build -f docker/Dockerfile -t v2x-emu .        (from the repository root)
#
# The builder stage compiles the emulator with the official Rust image; the runtime
# stage holds only the binary on Debian slim. Override the bases with
# --build-arg RUST_IMAGE=... / RUNTIME_IMAGE=... (docker/make-base-images.sh makes both
# locally, from Debian's packages, where no registry is reachable).
ARG RUST_IMAGE=rust:1.95-bookworm
ARG RUNTIME_IMAGE=debian:bookworm-slim

FROM ${RUST_IMAGE} AS build
# Lets a cleanup find this stage's image (it is untagged once the build is done).
LABEL org.v2x-emu.stage=build
WORKDIR /src
# No debug info in the image: a smaller binary and a faster build.
ENV CARGO_PROFILE_RELEASE_DEBUG=0
# --build-arg FEATURES=security for DDS Security (the builder needs libssl-dev).
ARG FEATURES=
# 1. The dependencies, from the manifests alone (every crate's sources a stub): this
#    layer stays in the build cache until Cargo.toml or Cargo.lock change, so a build
#    after a source edit compiles the project's own crates only (minutes, where the
#    whole tree takes about 20 on 2 cores).
COPY Cargo.toml Cargo.lock ./
COPY crates/v2x-core/Cargo.toml crates/v2x-core/
COPY crates/v2x-etsi/Cargo.toml crates/v2x-etsi/
COPY crates/v2x-msgs/Cargo.toml crates/v2x-msgs/
COPY crates/v2x-ros2/Cargo.toml crates/v2x-ros2/
COPY crates/v2x-record/Cargo.toml crates/v2x-record/
COPY crates/v2x-sumo/Cargo.toml crates/v2x-sumo/
RUN for c in v2x-core v2x-etsi v2x-msgs v2x-ros2 v2x-record v2x-sumo; do mkdir -p crates/$c/src && : > crates/$c/src/lib.rs; done \
    && mkdir -p src && : > src/lib.rs && echo 'fn main() {}' > src/main.rs \
    && cargo build --release --locked --bin v2x-emu ${FEATURES:+--features $FEATURES} \
    && rm -rf crates/*/src src target/release/.fingerprint/v2x* target/release/deps/*v2x*
# 2. The project: its sources, the presets and the .msg files (the type definitions
#    and hashes of crates/v2x-msgs include them).
COPY config ./config
COPY msg ./msg
COPY crates ./crates
COPY src ./src
# Sources from the build context keep their own times, which may predate the stubs'
# build: touch them so cargo rebuilds the project's crates.
RUN find crates src -name '*.rs' -exec touch {} + \
    && cargo build --release --locked --bin v2x-emu ${FEATURES:+--features $FEATURES}
# With `security` the binary links OpenSSL: take the builder's libssl/libcrypto along
# (same Debian release), so the slim runtime needs nothing more.
RUN mkdir -p /src/libs && ldd target/release/v2x-emu | awk '/libssl|libcrypto/ {print $3}' | xargs -r cp -t /src/libs

FROM ${RUNTIME_IMAGE}
COPY --from=build /src/target/release/v2x-emu /usr/local/bin/v2x-emu
COPY --from=build /src/libs/ /usr/local/lib/v2x-emu/
ENV LD_LIBRARY_PATH=/usr/local/lib/v2x-emu
# In a container the other processes of a run are other hosts: discover over the
# subnet (compose puts every service on an internal network with no route out).
ENV ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
WORKDIR /out
ENTRYPOINT ["v2x-emu"]
CMD ["--help"]
