#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages mobmanip needs that are not installed yet.
# Usage: scripts/install_deps.sh [--with-video] [--with-kdl] [--with-plots] [--with-python] [--with-web]
#                                [--with-xvfb]
#   --with-video  ffmpeg (rover_sim --video)
#   --with-kdl    Orocos KDL (the benchmark baselines)
#   --with-plots  matplotlib, numpy and Pillow for Python 3 (scripts/experiments/, scripts/render_arm_line.py;
#                 pip users: pip install -r scripts/requirements.txt)
#   --with-python the Python headers and venv (building the Python package: scripts/python_env.sh)
#   --with-web    node and npm (building rover_sim --replay-html's viewer, web/), Chromium and ChromeDriver
#                 (the page's browser tests, test/python/test_replay_html.py; selenium comes from pip)
#   --with-xvfb   a virtual X server (the live viewer's tests, test/render/live_viewer_test.cpp, start one)
set -euo pipefail

packages=(build-essential cmake ninja-build pkg-config python3
          libeigen3-dev libgtest-dev libbenchmark-dev
          libode-dev liburdfdom-dev liburdfdom-tools libassimp-dev libtinyxml2-dev
          libosmesa6-dev libpng-dev libx11-dev)
for arg in "$@"; do
  case "$arg" in
    --with-video) packages+=(ffmpeg) ;;
    --with-kdl) packages+=(liborocos-kdl-dev) ;;
    --with-xvfb) packages+=(xvfb) ;;
    --with-plots) packages+=(python3-matplotlib python3-numpy python3-pil) ;;
    --with-python) packages+=(python3-dev python3-venv) ;;
    --with-web)
      packages+=(chromium chromium-driver)
      # a node of another origin (which brings its own npm) is kept: Debian's npm would conflict with it
      command -v node >/dev/null || packages+=(nodejs)
      command -v npm >/dev/null || packages+=(npm)
      ;;
    *) echo "install_deps.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
