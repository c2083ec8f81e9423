# syntax=docker/dockerfile:1
# Build stage: compile the release binary (static files are embedded in it).
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
# The dependencies first, in a layer of their own that is rebuilt only when
# Cargo.toml or Cargo.lock change: a stand-in crate with the same manifest (every
# target it names must exist) builds them all.
COPY Cargo.toml Cargo.lock ./
RUN mkdir -p src benches \
    && echo 'fn main() {}' > src/main.rs \
    && touch src/lib.rs \
    && for bench in control api open_loop; do echo 'fn main() {}' > "benches/$bench.rs"; done \
    && cargo build --release --locked --bin bangbang \
    && rm -rf src benches
# Then the crate itself. COPY keeps the files' times, which may be older than the
# stand-in's build: touch them so cargo rebuilds the crate.
COPY src ./src
COPY static ./static
COPY benches ./benches
RUN touch src/lib.rs src/main.rs \
    && cargo build --release --locked --bin bangbang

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
