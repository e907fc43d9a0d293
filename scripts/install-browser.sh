#!/usr/bin/env bash
# Installs what tests/serve_browser.py needs: Debian's chromium and chromium-driver (headless
# Chromium and its WebDriver) and Selenium (PyPI). Installs only what is missing.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
missing_apt=()
command -v chromium >/dev/null || missing_apt+=(chromium)
command -v chromedriver >/dev/null || missing_apt+=(chromium-driver)
if ((${#missing_apt[@]})); then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq "${missing_apt[@]}" >/dev/null
fi
python3 -c "import selenium" 2>/dev/null || python3 -m pip install -q selenium
echo "browser: $(chromium --version), $(chromedriver --version | cut -d' ' -f1-2), selenium $(python3 -c 'import selenium; print(selenium.__version__)')"
