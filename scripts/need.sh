# Sourced by the test scripts: `need COMMAND PACKAGE` installs the Debian PACKAGE with apt-get
# when COMMAND is missing (as root), and otherwise stops with a message naming the package.
need() {
    command -v "$1" >/dev/null 2>&1 && return 0
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "installing $2 (for $1)"
        apt-get update -qq >/dev/null 2>&1 || true
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$2" >/dev/null || true
    fi
    command -v "$1" >/dev/null 2>&1 || { echo "error: $1 is missing: install the Debian package $2"; exit 1; }
}
