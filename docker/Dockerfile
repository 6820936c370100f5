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
COPY Cargo.toml Cargo.lock ./
COPY config ./config
COPY src ./src
# The .msg files: the type definitions and hashes (src/ros2/typedesc.rs) include them.
COPY msg ./msg
# No debug info in the image: a smaller binary and a faster build.
ENV CARGO_PROFILE_RELEASE_DEBUG=0
# --build-arg FEATURES=security for DDS Security (the builder needs libssl-dev).
ARG FEATURES=
RUN cargo build --release --locked --bin v2x-emu ${FEATURES:+--features $FEATURES}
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
