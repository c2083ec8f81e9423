# syntax=docker/dockerfile:1
# Build stage: compile the release binary (static files are embedded in it).
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock ./
COPY src ./src
COPY static ./static
COPY benches ./benches
RUN cargo build --release --locked --bin bangbang

# Run stage: just the binary, as an unprivileged user.
FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin bangbang
COPY --from=build /src/target/release/bangbang /usr/local/bin/bangbang
USER 10001
# `docker stop` waits 10 s before SIGKILL: finish requests in flight within 8.
ENV BANGBANG_ADDR=0.0.0.0:8080 BANGBANG_SHUTDOWN_GRACE=8 RUST_LOG=info
EXPOSE 8080
# A real check: GET /healthz on the port BANGBANG_ADDR names (no curl in the image).
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 \
    CMD ["/usr/local/bin/bangbang", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/bangbang"]
CMD ["serve"]
