# cmerl on Debian 12: the same install script as `make test`, then build and test.
# (No Docker engine runs on the development machines; kept in step with scripts/install_deps.sh.)
FROM debian:12
WORKDIR /cmerl
COPY scripts/install_deps.sh scripts/install_deps.sh
RUN scripts/install_deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN make build && make test
ENTRYPOINT ["/cmerl/build/cmerl"]
