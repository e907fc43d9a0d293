#!/usr/bin/env python3
"""The designer page in a real headless Chromium (Selenium WebDriver, Debian's chromedriver).

Usage: tests/serve_browser.py BINARY OUT_DIR [--docs]

Starts `BINARY serve configs/optimal.yaml --port 0`, then: types a bad value into the editor and
checks that the located error shown at its line is the CLI's message for the same text; drags
pin F and checks that the page's e_peak is exactly what `check --json` gives for the editor's
text; downloads the STL and compares it byte for byte with `build`'s; runs "search around here"
and loads the winner; loads configs/range-120.yaml (an Arc BC span of 120°, no methods
comparison) and configs/pair.yaml (a pair) and checks their figures against `check --json`. Saves screenshots into OUT_DIR (and docs/serve.png with --docs). Prints
`browser: N passed, M failed` and exits non-zero on any failure.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY, OUT = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
DOCS = "--docs" in sys.argv
os.makedirs(OUT, exist_ok=True)
TMP = tempfile.mkdtemp()
DOWNLOADS = os.path.join(TMP, "downloads")
os.makedirs(DOWNLOADS)
results = []


def check(name, ok, detail=""):
    results.append(ok)
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail), flush=True)


def wait(what, predicate, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        try:
            if predicate():
                return True
        except Exception:  # the page may be between two renders
            pass
        time.sleep(0.1)
    raise TimeoutError("waited %d s for %s" % (timeout, what))


def idle(driver):
    wait("the page to answer every change", lambda: driver.execute_script("return window.pulleygenIdle()"))


def editor_text(driver):
    return driver.execute_script("return document.getElementById('editor').value")


def write_spec(text):
    path = os.path.join(TMP, "spec.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def select_in_editor(driver, start, end):
    driver.execute_script(
        "const e = document.getElementById('editor'); e.focus(); e.setSelectionRange(arguments[0], arguments[1]);",
        start, end)


def test_bad_value(driver):
    text = editor_text(driver)
    at = text.index("steps: 450") + len("steps: ")
    select_in_editor(driver, at, at + 3)
    driver.find_element(By.ID, "editor").send_keys("0")
    idle(driver)
    box = driver.find_element(By.ID, "inline-error")
    shown = box.text
    bad = editor_text(driver)
    line = bad[: bad.index("steps: 0")].count("\n") + 1
    cli = subprocess.run([BINARY, "check", write_spec(bad)], capture_output=True, text=True)
    check("a bad value gets the CLI's message", cli.returncode == 2 and cli.stderr.strip().endswith(": " + shown),
          "page %r, CLI %r" % (shown, cli.stderr))
    check("the error is shown at its line", box.is_displayed() and box.get_attribute("data-line") == str(line)
          and driver.find_element(By.CSS_SELECTOR, "#backdrop .err-line").get_attribute("data-line") == str(line)
          and shown.startswith("line %d column " % line), "line %d, box %r" % (line, shown))
    driver.save_screenshot(os.path.join(OUT, "serve-error.png"))
    select_in_editor(driver, at, at + 1)
    driver.find_element(By.ID, "editor").send_keys("450")
    idle(driver)
    check("the fixed value clears the error", not box.is_displayed(), box.text)


def test_drag(driver):
    before = driver.find_element(By.ID, "fig-e_peak").get_attribute("data-value")
    pin = driver.find_element(By.ID, "pin-f")
    actions = ActionChains(driver).move_to_element(pin).click_and_hold()
    for _ in range(6):
        actions.move_by_offset(-4, 3).pause(0.05)
    actions.release().perform()
    idle(driver)
    text = editor_text(driver)
    f = re.search(r"f: \[([-0-9.]+), ([-0-9.]+)\]", text)
    moved = f is not None and (float(f.group(1)), float(f.group(2))) != (-45.0, 2.0)
    check("dragging pin F changes the spec", moved, f.group(0) if f else text)
    cli = subprocess.run([BINARY, "check", "--json", write_spec(text)], capture_output=True, text=True)
    page = float(driver.find_element(By.ID, "fig-e_peak").get_attribute("data-value"))
    expected = json.loads(cli.stdout)["e_peak"] if cli.stdout else None
    check("e_peak is exactly check --json's", page == expected and str(page) != before,
          "page %r (before %s), check --json %r" % (page, before, expected))
    return text


def test_download(driver, text):
    driver.find_element(By.ID, "download-stl").click()
    path = os.path.join(DOWNLOADS, "optimal.stl")
    wait("the STL download", lambda: os.path.exists(path) and not any(n.endswith(".crdownload") for n in os.listdir(DOWNLOADS)))
    out = os.path.join(TMP, "build")
    subprocess.run([BINARY, "build", write_spec(text), "-o", out, "--format", "stl"], capture_output=True, check=True)
    with open(path, "rb") as a, open(os.path.join(out, "optimal", "optimal.stl"), "rb") as b:
        got, built = a.read(), b.read()
    check("the downloaded STL is build's, byte for byte", got == built, "%d against %d bytes" % (len(got), len(built)))


def test_search(driver):
    driver.find_element(By.ID, "search-start").click()
    status = driver.find_element(By.ID, "search-status")
    wait("the search", lambda: status.get_attribute("data-state") in ("done", "failed", "cancelled"), timeout=180)
    check("the search finishes with a winner", status.get_attribute("data-state") == "done", status.text)
    driver.find_element(By.ID, "search-load").click()
    idle(driver)
    check("the winner loads into the editor", "-around" in editor_text(driver)
          and driver.find_element(By.ID, "status").text == "passed", driver.find_element(By.ID, "status").text)


def load_text(driver, text):
    driver.execute_script(
        "const e = document.getElementById('editor'); e.value = arguments[0];"
        "e.dispatchEvent(new Event('input'));", text)
    idle(driver)
    # /api/analyze (the budget and, for a pair, the partner) follows after a quiet spell.
    wait("the full analysis", lambda: driver.find_element(By.ID, "fig-p95").text != "…", timeout=120)


def test_other_designs(driver):
    """Designs unlike the paper's: an Arc BC span of 120° (no methods comparison) and a pair."""
    for config in ["configs/range-120.yaml", "configs/pair.yaml"]:
        with open(os.path.join(ROOT, config)) as f:
            text = f.read()
        load_text(driver, text)
        cli = json.loads(subprocess.run([BINARY, "check", "--json", config], cwd=ROOT,
                                        capture_output=True, text=True).stdout)
        status = driver.find_element(By.ID, "status").text
        mc = cli["tolerance"]["monte_carlo"]["all"]
        half = (mc["p95_ci95"][1] - mc["p95_ci95"][0]) / 2
        d = min(6, max(0, math.ceil(-math.log10(half))))
        shown = "%.*f (95 %% CI %.*f–%.*f)" % (d, mc["p95"], d, mc["p95_ci95"][0], d, mc["p95_ci95"][1])
        p95 = driver.find_element(By.ID, "fig-p95").text
        check(config + ": the p95 is shown with its 95 % interval, to the digits it supports",
              p95 == shown, "%r, expected %r" % (p95, shown))
        page = float(driver.find_element(By.ID, "fig-e_peak").get_attribute("data-value"))
        check(config + ": the page shows its figures", status in ("passed", "failed validation")
              and page == cli["e_peak"], "status %r, e_peak %r against %r" % (status, page, cli["e_peak"]))
        if "methods" not in cli:
            check(config + ": no methods comparison, said so",
                  driver.find_element(By.ID, "fig-e1").text == "—"
                  and "cannot take this design" in driver.find_element(By.CSS_SELECTOR, "#figures .advice").text)
        if "partner" in cli:
            drawn = driver.find_elements(By.ID, "partner-outline")
            check(config + ": the partner groove is drawn", len(drawn) == 1
                  and len(drawn[0].get_attribute("points").split()) == len(cli["partner"]["outline"]),
                  "%d outlines drawn" % len(drawn))
            shown = driver.find_element(By.ID, "fig-partner").get_attribute("data-value")
            check(config + ": the partner groove's e_peak is check --json's",
                  float(shown) == cli["partner"]["e_peak"], "page %r, check --json %r" % (shown, cli["partner"]["e_peak"]))
        driver.save_screenshot(os.path.join(OUT, "serve-" + os.path.basename(config).replace(".yaml", ".png")))


def main():
    server = subprocess.Popen([BINARY, "serve", "configs/optimal.yaml", "--port", "0"], cwd=ROOT,
                              stdout=subprocess.PIPE, text=True)
    url = re.search(r"http://\S+", server.stdout.readline()).group(0)
    options = webdriver.ChromeOptions()
    for arg in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1600,1000"]:
        options.add_argument(arg)
    options.binary_location = "/usr/bin/chromium"
    options.add_experimental_option("prefs", {"download.default_directory": DOWNLOADS, "download.prompt_for_download": False})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": DOWNLOADS})
        driver.get(url)
        wait("the first analysis", lambda: driver.find_element(By.ID, "fig-e_peak"))
        idle(driver)
        check("the page shows the spec's e_peak", driver.find_element(By.ID, "fig-e_peak").text == "+0.113497")
        test_bad_value(driver)
        text = test_drag(driver)
        test_download(driver, text)
        driver.save_screenshot(os.path.join(OUT, "serve.png"))
        if DOCS:
            driver.save_screenshot(os.path.join(ROOT, "docs", "serve.png"))
        test_search(driver)
        driver.save_screenshot(os.path.join(OUT, "serve-search.png"))
        test_other_designs(driver)
    except Exception as e:  # a step that cannot run is a failure, never a skip
        check("the browser steps ran", False, repr(e))
        driver.save_screenshot(os.path.join(OUT, "serve-failure.png"))
    finally:
        driver.quit()
        server.kill()
    failed = results.count(False)
    print("browser: %d passed, %d failed" % (results.count(True), failed))
    sys.exit(1 if failed else 0)


main()
