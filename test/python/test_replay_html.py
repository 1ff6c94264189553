"""rover_sim --replay-html in headless Chromium, driven by Selenium: the page loads without console errors,
its animation plays, the rover's silhouette matches the off-screen renderer's from the same camera at the
same time, and a minute of rocks.world loads and plays within 3 s (docs/viewer.md)."""

import base64
import os
import shutil
import subprocess
import time

import numpy as np
import pytest

import mobmanip

webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (scripts/python_env.sh)")

ROVER_SIM = os.environ.get("MOBMANIP_ROVER_SIM")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")

pytestmark = [
    pytest.mark.skipif(not ROVER_SIM, reason="MOBMANIP_ROVER_SIM is not set (the test compares with rover_sim)"),
    pytest.mark.skipif(not CHROMIUM or not CHROMEDRIVER,
                       reason="chromium and chromedriver are not installed (Debian: chromium chromium-driver)"),
]

# the camera both sides use: beside the rover's path, looking at it across (simulator coordinates, m)
EYE, TARGET, FOV = (0.6, -3.0, 1.2), (0.6, 0.0, 0.3), 40.0
SIZE = (320, 240)


def write_page(tmp, name, args):
    page = tmp / f"{name}.html"
    r = subprocess.run([ROVER_SIM, "--quiet", "--summary", os.devnull, *args, "--replay-html", str(page)],
                       capture_output=True, text=True, timeout=600)
    if r.returncode == 2 and "without the web viewer" in r.stderr:
        pytest.skip("this rover_sim was built without the web viewer (no node and npm at configure time, or "
                    "MOBMANIP_BUILD_WEB_VIEWER off)")
    assert r.returncode == 0, r.stderr
    return page


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("replay_html")
    return {"flat": write_page(tmp, "flat", ["--world", "flat", "--duration", "3"])}


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--window-size=1000,800", "--force-device-scale-factor=1"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(options=options, service=webdriver.ChromeService(executable_path=CHROMEDRIVER))
    driver.set_script_timeout(60)
    yield driver
    driver.quit()


def url(page, **query):
    text = "&".join(f"{k}={v}" for k, v in query.items())
    return page.as_uri() + ("?" + text if text else "")


def load(browser, address, timeout=60.0):
    """Opens the page and waits for window.replayReady; returns the seconds it took."""
    browser.get("about:blank")  # the previous page unloaded (its WebGL context freed) before the clock starts
    browser.get_log("browser")  # forget what earlier pages logged
    start = time.perf_counter()
    browser.get(address)
    while not browser.execute_script("return window.replayReady === true"):
        assert time.perf_counter() - start < timeout, "the page never set window.replayReady"
        time.sleep(0.02)
    return time.perf_counter() - start


def pixels(browser):
    """The 3D view's pixels as a (height, width, 4) uint8 array."""
    w, h, data = browser.execute_script("""
        const c = document.getElementById('mobmanip-view');
        const t = document.createElement('canvas');
        t.width = c.width; t.height = c.height;
        const g = t.getContext('2d');
        g.drawImage(c, 0, 0);
        const d = g.getImageData(0, 0, t.width, t.height).data;
        let s = '';
        for (let i = 0; i < d.length; i += 0x8000) s += String.fromCharCode.apply(null, d.subarray(i, i + 0x8000));
        return [t.width, t.height, btoa(s)];""")
    return np.frombuffer(base64.b64decode(data), dtype=np.uint8).reshape(h, w, 4)


def camera_query():
    return {"eye": ",".join(map(str, EYE)), "target": ",".join(map(str, TARGET)), "fov": FOV,
            "size": f"{SIZE[0]}x{SIZE[1]}"}


def severe(browser):
    return [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]


def test_the_page_loads_without_console_errors(browser, pages):
    load(browser, url(pages["flat"]))
    time.sleep(0.5)  # a few frames played
    assert severe(browser) == []
    assert browser.find_element("id", "mobmanip-play").text == "pause"
    speeds = [o.get_attribute("value") for o in browser.find_elements("css selector", "#mobmanip-speed option")]
    assert "1" in speeds and len(speeds) > 2
    assert float(browser.find_element("id", "mobmanip-scrub").get_attribute("max")) == pytest.approx(2.97, abs=1e-6)
    # the plot is drawn: its canvas is not one colour
    spread = browser.execute_script("""
        const c = document.getElementById('mobmanip-plot');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let lo = 255, hi = 0;
        for (let i = 0; i < d.length; i += 4) { lo = Math.min(lo, d[i + 1]); hi = Math.max(hi, d[i + 1]); }
        return hi - lo;""")
    assert spread > 100
    # a bad parameter is one console error naming it, not a broken page
    browser.get(url(pages["flat"], eye="1,2"))
    time.sleep(0.3)
    messages = [e["message"] for e in severe(browser)]
    assert len(messages) == 1 and "eye=1,2" in messages[0], messages


def test_the_animation_plays(browser, pages):
    still = {}
    for t in (0.5, 2.5):
        load(browser, url(pages["flat"], t=t, paused=1, **camera_query()))
        assert browser.execute_script("return window.replayTime") == pytest.approx(t)
        still[t] = pixels(browser)
    changed = np.abs(still[0.5].astype(int) - still[2.5].astype(int)).max(axis=2) > 30
    assert changed.sum() > 200, "the rover did not move between 0.5 s and 2.5 s"
    # playing: the time advances and the picture follows
    load(browser, url(pages["flat"], **camera_query()))
    t0, a = browser.execute_script("return window.replayTime"), pixels(browser)
    time.sleep(1.0)
    t1, b = browser.execute_script("return window.replayTime"), pixels(browser)
    assert 0.2 < (t1 - t0) % 2.97 < 2.5
    assert (np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 30).sum() > 50
    # pause stops it
    browser.find_element("id", "mobmanip-play").click()
    t2 = browser.execute_script("return window.replayTime")
    time.sleep(0.3)
    assert browser.execute_script("return window.replayTime") == t2


def rover_mask_from_depth(depth):
    """The pixels of the off-screen frame that are the rover: each pixel's point (from its depth along the
    view axis) above the ground plane z = 0. flat.world holds nothing else in this camera's view."""
    h, w = depth.shape
    eye, target = np.array(EYE), np.array(TARGET)
    forward = (target - eye) / np.linalg.norm(target - eye)
    side = np.cross(forward, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    up = np.cross(side, forward)
    tan_half = np.tan(np.radians(FOV) / 2)
    x = (2 * (np.arange(w) + 0.5) / w - 1) * tan_half * w / h
    y = (1 - 2 * (np.arange(h) + 0.5) / h) * tan_half
    rays = forward + x[None, :, None] * side + y[:, None, None] * up  # unit length along the view axis
    with np.errstate(invalid="ignore"):
        z = eye[2] + depth * rays[..., 2]
    return np.isfinite(depth) & (z > 0.03)


def test_the_rovers_silhouette_matches_the_renderers(browser, pages):
    # a key of the replay: 60 frames of 33 steps, 1.98 s
    t, steps = 1.98, 1980
    load(browser, url(pages["flat"], t=t, paused=1, silhouette=1, **camera_query()))
    page = pixels(browser)[..., :3].astype(int)
    assert severe(browser) == []
    web = page.min(axis=2) > 127
    # drawn flat white on black: nothing but the two
    assert ((page.max(axis=2) < 20) | web).mean() > 0.995
    sim = mobmanip.Simulator("flat", duration=3)
    assert sim.step(steps) == steps
    _, depth = mobmanip.Renderer(*SIZE).render_rgbd(sim, eye=list(EYE), target=list(TARGET), fov_deg=FOV)
    gl = rover_mask_from_depth(depth)
    assert gl.sum() > 2000, "the rover is not in the off-screen frame"
    iou = (web & gl).sum() / (web | gl).sum()
    print(f"silhouette intersection over union {iou:.3f} ({web.sum()} and {gl.sum()} pixels)")
    assert iou >= 0.90, f"intersection over union {iou:.3f}"


def test_a_minute_of_rocks_loads_and_plays_within_3_s(browser, tmp_path):
    # 60 s at 30 fps; speed 0.15 so that the mission lasts the minute (docs/viewer.md)
    page = write_page(tmp_path, "rocks60", ["--world", "rocks", "--duration", "60", "--fps", "30",
                                            "--set", "speed=0.15"])
    # the page's own clock, from the navigation's start: the first frame drawn, and the first one played on;
    # the best of three loads, so that another process's burst on the same cores is not counted
    loads = []
    for _ in range(3):
        seconds = load(browser, url(page))
        assert severe(browser) == []
        deadline = time.perf_counter() + 10
        while not browser.execute_script("return window.replayTimings.playing"):
            assert time.perf_counter() < deadline, "the animation does not play"
            time.sleep(0.02)
        timings = browser.execute_script("return window.replayTimings")
        loads.append((timings["playing"] / 1000, timings["drawn"] / 1000, seconds))
    duration = float(browser.find_element("id", "mobmanip-scrub").get_attribute("max"))
    assert duration == pytest.approx(59.994, abs=0.01)
    print(f"rocks 60 s replay page: {page.stat().st_size / 1e6:.2f} MB; "
          + "; ".join(f"first frame {d:.2f} s, playing {p:.2f} s after the navigation began, window.replayReady "
                      f"seen by WebDriver after {s:.2f} s" for p, d, s in loads))
    playing = min(p for p, _, _ in loads)
    assert playing <= 3.0, f"(playing, first frame, WebDriver) of each load: {loads}"
