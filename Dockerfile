# The skyweave image (docs/deployment.md): the base image of Debian's runtime libraries, made by
# scripts/docker-image.sh from debootstrap (no image registry is needed), plus this checkout's
# release binaries, configs and the services' entry point. Nothing is downloaded or compiled here:
# the build context is the staging folder scripts/docker-image.sh fills.
ARG BASE=skyweave-base:bookworm
FROM ${BASE}
COPY bin/ /opt/skyweave/bin/
COPY configs/ /opt/skyweave/configs/
COPY docker/ /opt/skyweave/docker/
ENV PATH=/opt/skyweave/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
WORKDIR /opt/skyweave
VOLUME /runs
# The services choose their role (docker-compose.yml); alone, the image runs the launcher.
ENTRYPOINT ["skyweave"]
CMD ["--help"]
