#!/usr/bin/python3
"""The page `jamsim view` writes, in a real browser: Debian's headless Chromium driven by
python3-selenium. Pages are made from traces of the shipped scenarios run by the jamsim under test.
Checks the drawn edge states against the trace, the step control (slider, keys, `#k=`), a decision's
plan, the absence of console errors, the frame rate on a 1,000 x 300 trace, the open time of a
50 MB trace, and the corrupt-trace error; takes a screenshot per shipped scenario.

Usage: test_viewer.py JAMSIM SOURCE_DIR OUT_DIR. Exit 77 (ctest: skipped) when Chromium,
chromedriver or selenium is missing, or when this jamsim was built without the viewer."""
import glob
import json
import os
import shutil
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import synthetic_trace  # noqa: E402

SKIP = 77
JAMSIM, SOURCE, OUT = (sys.argv[1:4] + [None, None, None])[:3]
STATE_RGB = {"up": (154, 165, 177), "normal": (240, 150, 0), "strong": (215, 38, 61),
             "recovered": (30, 120, 220), "wasted": (142, 68, 173), "jammed-up": (188, 189, 34)}


def skip(why):
    # CI installs Chromium and builds the viewer (scripts/setup.sh), so there a skip would hide a
    # broken set-up behind a green run: it fails instead.
    if os.environ.get("CI") == "true":
        print(f"FAILED under CI=true, where this cannot be skipped: {why}", flush=True)
        sys.exit(1)
    print(f"SKIPPED: {why}", flush=True)
    sys.exit(SKIP)


def find_browser():
    try:
        import selenium  # noqa: F401
    except ImportError:
        skip("python3-selenium is not installed (scripts/setup.sh installs it)")
    chromium = shutil.which("chromium")
    driver = shutil.which("chromedriver") or (
        "/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    if not chromium or not driver:
        skip("chromium or chromium-driver is not installed (scripts/setup.sh installs them)")
    return chromium, driver


def start_browser(chromium, driver):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                "--window-size=1400,1900", "--force-device-scale-factor=1"):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(driver), options=opts)


def jamsim(*args, check=True):
    r = subprocess.run([JAMSIM, *args], capture_output=True, text=True, timeout=300)
    if check and r.returncode != 0:
        raise AssertionError(f"jamsim {' '.join(args)}: exit {r.returncode}: {r.stderr}")
    return r


def read_trace(path):
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def expected_state(step, e):
    """The link state of edge e at a step, for the binary link model (docs/viewer.md)."""
    jammed = e in step["normal"] or e in step["strong"]
    up = e in step["active"] if "active" in step else e not in step["down"]
    if e in step["recover"]:
        return "recovered" if jammed and up else "wasted"
    if not jammed:
        return "up"
    if up:
        return "jammed-up"
    return "strong" if e in step["strong"] else "normal"


class Pages:
    """The shipped scenarios' traces and pages, made once."""
    made = {}

    @classmethod
    def page(cls, name):
        if name not in cls.made:
            trace = os.path.join(OUT, f"{name}.trace.jsonl")
            html = os.path.join(OUT, f"{name}.html")
            jamsim("run", os.path.join(SOURCE, "scenarios", f"{name}.yaml"), "--trace", trace, "-q")
            jamsim("view", trace, "--out", html)
            cls.made[name] = (trace, html)
        return cls.made[name]


class ViewerTest(unittest.TestCase):
    browser = None

    @classmethod
    def setUpClass(cls):
        cls.browser = start_browser(*BROWSER)

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()

    def open(self, html, fragment=""):
        b = self.browser
        b.get("about:blank")
        b.get_log("browser")  # drop what came before
        b.get("file://" + html + fragment)
        for _ in range(200):
            if b.execute_script("return document.body.dataset.ready === 'true' || "
                                "!document.getElementById('fatal').hidden"):
                break
            time.sleep(0.05)
        fatal = b.find_element("id", "fatal")
        self.assertFalse(fatal.is_displayed(), f"the page says: {fatal.text}")

    def js(self, script, *args):
        return self.browser.execute_script(script, *args)

    def k(self):
        return int(self.browser.find_element("id", "step-label").get_attribute("data-k"))

    def assert_no_console_error(self):
        errors = [e for e in self.browser.get_log("browser") if e["level"] == "SEVERE"]
        self.assertEqual(errors, [], "console errors")

    def drawn_state(self, e):
        """The state whose colour is drawn at edge e's midpoint on the network canvas."""
        rgb = self.js("""
            const c = document.getElementById('network');
            const [x, y] = jamsimView.edgeMidpoint(arguments[0]);
            const r = window.devicePixelRatio || 1;
            const d = c.getContext('2d').getImageData(Math.round(x * r) - 1, Math.round(y * r) - 1, 3, 3).data;
            let best = null, far = -1;
            for (let i = 0; i < d.length; i += 4) {
              const f = Math.abs(255 - d[i]) + Math.abs(255 - d[i + 1]) + Math.abs(255 - d[i + 2]);
              if (d[i + 3] > 0 && f > far) { far = f; best = [d[i], d[i + 1], d[i + 2]]; }
            }
            return best;""", e)
        self.assertIsNotNone(rgb, f"nothing drawn at edge {e}'s midpoint")
        return min(STATE_RGB, key=lambda s: sum((a - b) ** 2 for a, b in zip(STATE_RGB[s], rgb)))

    def check_step(self, steps, k):
        self.js("jamsimView.setK(arguments[0]); jamsimView.renderNow();", k)
        self.assertEqual(self.k(), k)
        step = next(s for s in steps if s["k"] == k)
        for e in range(len(self.js("return jamsimView.model.edges"))):
            want = expected_state(step, e)
            self.assertEqual(self.js("return jamsimView.edgeState(arguments[0], arguments[1])", k, e),
                             want, f"step {k}, edge {e}: the page's model")
            self.assertEqual(self.drawn_state(e), want, f"step {k}, edge {e}: the drawn colour")

    def test_edge_states_at_every_step_match_the_trace_including_wasted_recoveries(self):
        trace, html = Pages.page("scripted-waste")
        steps = [r for r in read_trace(trace) if r["type"] == "step"]
        self.open(html)
        for s in steps:
            self.check_step(steps, s["k"])
        # The scenario's two wasted recoveries (its comment): edge 1 at step 3, edge 0 at step 6.
        self.assertEqual(self.js("return jamsimView.edgeState(3, 1)"), "wasted")
        self.assertEqual(self.js("return jamsimView.edgeState(6, 0)"), "wasted")
        self.assertEqual(self.js("return jamsimView.edgeState(2, 1)"), "recovered")
        self.assert_no_console_error()

    def test_a_strong_jam_is_drawn_as_one(self):
        trace, html = Pages.page("paper-case-1-costly-strong")
        steps = [r for r in read_trace(trace) if r["type"] == "step"]
        strong = [(s["k"], e) for s in steps for e in s["strong"] if e not in s["recover"]]
        if not strong:
            trace, html = Pages.page("paper-case-1")
            steps = [r for r in read_trace(trace) if r["type"] == "step"]
            strong = [(s["k"], e) for s in steps for e in s["strong"] if e not in s["recover"]]
        self.assertTrue(strong, "no shipped scenario's trace has a strong jam")
        self.open(html)
        k, e = strong[0]
        self.check_step(steps, k)
        self.assertEqual(self.drawn_state(e), "strong")
        self.assert_no_console_error()

    def test_the_slider_and_the_arrow_keys_change_the_step(self):
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.keys import Keys
        _, html = Pages.page("paper-case-1")
        self.open(html)
        self.assertEqual(self.k(), 0)
        body = self.browser.find_element("tag name", "body")
        body.send_keys(Keys.ARROW_RIGHT)
        self.assertEqual(self.k(), 1)
        body.send_keys(Keys.SHIFT, Keys.ARROW_RIGHT)
        self.assertEqual(self.k(), 11)
        body.send_keys(Keys.ARROW_LEFT)
        self.assertEqual(self.k(), 10)
        slider = self.browser.find_element("id", "step-slider")
        ActionChains(self.browser).move_to_element_with_offset(
            slider, slider.size["width"] // 4, 0).click().perform()
        after_click = self.k()
        self.assertGreater(after_click, 10)
        slider.send_keys(Keys.ARROW_RIGHT)
        self.assertEqual(self.k(), after_click + 1)
        self.browser.find_element("id", "step-prev").click()
        self.assertEqual(self.k(), after_click)
        time.sleep(0.4)  # the fragment is written once the step rests
        self.assertEqual(self.js("return location.hash"), f"#k={after_click}")
        self.assert_no_console_error()

    def test_play_advances_the_step_and_pause_stops_it(self):
        from selenium.webdriver.support.ui import Select
        _, html = Pages.page("paper-case-1")
        self.open(html)
        Select(self.browser.find_element("id", "step-speed")).select_by_value("60")
        play = self.browser.find_element("id", "step-play")
        play.click()
        time.sleep(0.6)
        play.click()
        self.assertEqual(play.text, "play")
        stopped = self.k()
        self.assertGreater(stopped, 3)
        time.sleep(0.3)
        self.assertEqual(self.k(), stopped)
        self.assert_no_console_error()

    def test_the_wheel_zooms_the_step_axis_and_a_double_click_shows_every_step(self):
        from selenium.webdriver.common.action_chains import ActionChains
        _, html = Pages.page("paper-case-1")
        self.open(html)
        self.assertEqual(self.js("return jamsimView.viewRange()"), [0, 149])
        over = self.browser.find_elements("css selector", "#series .u-over")[0]
        for _ in range(3):
            self.js("arguments[0].dispatchEvent(new WheelEvent('wheel', {deltaY: -100, "
                    "clientX: arguments[0].getBoundingClientRect().left + 100, "
                    "clientY: arguments[0].getBoundingClientRect().top + 20, bubbles: true, "
                    "cancelable: true}))", over)
        self.js("jamsimView.renderNow()")
        first, last = self.js("return jamsimView.viewRange()")
        self.assertLess(last - first, 100)
        ActionChains(self.browser).double_click(over).perform()
        self.assertEqual(self.js("return jamsimView.viewRange()"), [0, 149])
        self.assert_no_console_error()

    def test_peer_and_error_events_are_on_the_timeline_and_in_the_summary(self):
        from selenium.webdriver.common.action_chains import ActionChains
        trace, _ = Pages.page("scripted-waste")
        with open(trace, encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
        lines.insert(1, '{"type":"peer","k":0,"peer":"attacker","event":"joined","name":"greedy",'
                        '"endpoint":"unix:/tmp/a.sock"}\n')
        lines.insert(len(lines) - 1, '{"type":"error","k":12,"message":"the attacker peer left"}\n')
        cosim = os.path.join(OUT, "cosim-events.trace.jsonl")
        with open(cosim, "w", encoding="utf-8") as f:
            f.writelines(lines)
        html = os.path.join(OUT, "cosim-events.html")
        jamsim("view", cosim, "--out", html)
        self.open(html)
        self.assertFalse(self.browser.find_element("id", "problems").is_displayed())
        self.assertIn("k = 12: the attacker peer left", self.browser.find_element("id", "summary").text)
        timeline = self.browser.find_element("id", "timeline")
        x = self.js("return jamsimView.timelineX(0)")
        ActionChains(self.browser).move_to_element_with_offset(
            timeline, int(x - timeline.size["width"] / 2), int(timeline.size["height"] / 3)
        ).click().perform()
        details = self.browser.find_element("id", "details").text
        self.assertIn("peer event at k = 0", details)
        self.assertIn("greedy", details)
        self.assert_no_console_error()

    def test_states_of_dimension_two_are_shown_by_their_norm_or_a_chosen_dimension(self):
        from selenium.webdriver.support.ui import Select
        trace = os.path.join(OUT, "synthetic-d2.trace.jsonl")
        synthetic_trace.write(trace, steps=50, agents=6, edge_count=9, dim=2)
        html = os.path.join(OUT, "synthetic-d2.html")
        jamsim("view", trace, "--out", html)
        self.open(html)
        menu = Select(self.browser.find_element("id", "dim-select"))
        self.assertEqual([o.text for o in menu.options], ["norm", "dimension 0", "dimension 1"])
        series = self.browser.find_element("id", "series")
        self.assertIn("states (norm)", series.text)
        menu.select_by_visible_text("dimension 1")
        self.assertIn("states (dimension 1)", series.text)
        self.assert_no_console_error()

    def test_the_url_fragment_restores_a_step(self):
        trace, html = Pages.page("paper-case-1")
        steps = [r for r in read_trace(trace) if r["type"] == "step"]
        self.open(html, "#k=17")
        self.assertEqual(self.k(), 17)
        self.js("jamsimView.renderNow()")
        self.check_step(steps, 17)
        self.assert_no_console_error()

    def test_selecting_a_decision_shows_its_plan_and_highlights_its_edges(self):
        from selenium.webdriver.common.action_chains import ActionChains
        trace, html = Pages.page("scripted-waste")
        decisions = [r for r in read_trace(trace) if r["type"] == "decision"]
        n, d = next((i, d) for i, d in enumerate(decisions)
                    if d["player"] == "defender" and any(a["recover"] for a in d["plan"]))
        self.open(html)
        x, y = self.js("return jamsimView.decisionPosition(arguments[0])", n)
        timeline = self.browser.find_element("id", "timeline")
        ActionChains(self.browser).move_to_element_with_offset(
            timeline, int(x - timeline.size["width"] / 2), int(y - timeline.size["height"] / 2)
        ).click().perform()
        details = self.browser.find_element("id", "details").text
        self.assertIn(f"defender's decision at k = {d['k']}", details)
        self.assertIn(f"commit\n[{d['commit'][0]}, {d['commit'][1]}]", details)
        for a in d["plan"]:
            self.assertIn(f"k = {a['k']}", details)
            self.assertIn("recover {" + ", ".join(map(str, a["recover"])) + "}", details)
        self.assertEqual(self.k(), d["k"])
        planned = next(a["recover"] for a in d["plan"] if a["k"] == d["k"])
        self.assertEqual(self.js("return jamsimView.highlighted()"), sorted(planned))
        self.assert_no_console_error()

    def test_a_second_trace_opens_beside_the_first_with_its_first_divergence_marked(self):
        trace, html = Pages.page("paper-case-1")
        with open(trace, encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
        at = next(i for i, line in enumerate(lines) if line.startswith('{"type":"step","k":20,'))
        step = json.loads(lines[at])
        step["z"] += 1.0
        lines[at] = json.dumps(step, separators=(",", ":")) + "\n"
        other = os.path.join(OUT, "paper-case-1-changed.trace.jsonl")
        with open(other, "w", encoding="utf-8") as f:
            f.writelines(lines)
        self.open(html)
        self.browser.find_element("id", "compare-file").send_keys(other)
        for _ in range(100):
            if self.js("return document.body.dataset.compared"):
                break
            time.sleep(0.05)
        self.assertEqual(self.js("return document.body.dataset.compared"), "20")
        text = self.browser.find_element("id", "compare-text").text
        self.assertIn(f"First divergence at line {at + 1} (a step record, k = 20)", text)
        self.assertIn("z:", text)
        self.assertTrue(self.browser.find_element("id", "network-b").is_displayed())
        self.assert_no_console_error()

    def test_a_record_the_page_cannot_draw_is_named_in_the_page(self):
        trace, _ = Pages.page("scripted-waste")
        odd = os.path.join(OUT, "odd-record.trace.jsonl")
        with open(trace, encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
        lines.insert(3, '{"type":"mystery","k":0}\n')
        with open(odd, "w", encoding="utf-8") as f:
            f.writelines(lines)
        html = os.path.join(OUT, "odd-record.html")
        jamsim("view", odd, "--out", html)
        self.open(html)
        problems = self.browser.find_element("id", "problems")
        self.assertTrue(problems.is_displayed())
        self.assertIn("line 4: a `mystery` record", problems.text)
        self.assert_no_console_error()

    def test_a_corrupt_trace_is_refused_with_exit_2_and_no_page(self):
        trace, _ = Pages.page("scripted-waste")
        bad = os.path.join(OUT, "corrupt.trace.jsonl")
        with open(trace, encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
        lines[3] = lines[3][: len(lines[3]) // 2] + "\n"  # a whole line that is not JSON
        with open(bad, "w", encoding="utf-8") as f:
            f.writelines(lines)
        page = os.path.join(OUT, "corrupt.html")
        if os.path.exists(page):
            os.remove(page)
        r = jamsim("view", bad, "--out", page, check=False)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(f"{bad}:4:", r.stderr)
        self.assertFalse(os.path.exists(page))

    def synthetic_1000x300(self):
        """A 1,000-step, 300-edge trace whose step records carry `down`, as big graphs' may, and whose
        header has `positions`; and its page."""
        trace = os.path.join(OUT, "synthetic-1000x300.trace.jsonl")
        html = os.path.join(OUT, "synthetic-1000x300.html")
        if not Pages.made.get("synthetic-1000x300"):
            synthetic_trace.write(trace, steps=1000, agents=100, edge_count=300, down_field=True,
                                  positions=True)
            jamsim("view", trace, "--out", html)
            Pages.made["synthetic-1000x300"] = (trace, html)
        return trace, html

    def test_a_big_graphs_down_field_and_the_headers_positions_are_used(self):
        trace, html = self.synthetic_1000x300()
        steps = [r for r in read_trace(trace) if r["type"] == "step"]
        self.open(html)
        self.assertIn("the trace header", self.browser.find_element("id", "layout-source").text)
        for k in (0, 499, 999):
            states = self.js("return jamsimView.model.edges.map((_, e) => jamsimView.edgeState("
                             "arguments[0], e))", k)
            self.assertEqual(states, [expected_state(steps[k], e) for e in range(300)], f"step {k}")
        self.assert_no_console_error()

    def test_scrubbing_1000_steps_of_300_edges_stays_above_30_frames_per_second(self):
        _, html = self.synthetic_1000x300()
        # A laptop's window (the whole page at once is 1400 x 1900 elsewhere in these tests); the
        # best of three runs of 300 frames, as the machine is shared (docs/performance.md).
        self.browser.set_window_size(1280, 900)
        try:
            self.open(html)
            runs = [self.browser.execute_async_script(
                "const done = arguments[arguments.length - 1];"
                "jamsimView.measureFps(300).then(done);") for _ in range(3)]
        finally:
            self.browser.set_window_size(1400, 1900)
        best = max(runs, key=lambda r: r["fps"])
        print("\nframe rate, 1,000 steps x 300 edges, 1280 x 900 window: "
              + ", ".join(f"{r['fps']:.1f}" for r in runs)
              + f" fps (best {best['fps']:.1f}; one redraw of every panel: {best['renderMs']:.2f} ms)",
              flush=True)
        self.assertGreaterEqual(best["fps"], 30)
        self.assert_no_console_error()

    def test_a_50_mb_trace_opens_in_under_5_seconds(self):
        trace = os.path.join(OUT, "synthetic-50mb.trace.jsonl")
        size = synthetic_trace.write(trace, steps=20000, agents=100, edge_count=300)
        html = os.path.join(OUT, "synthetic-50mb.html")
        t0 = time.monotonic()
        jamsim("view", trace, "--out", html)
        written = time.monotonic() - t0
        # The best of two openings, as the machine is shared (docs/performance.md).
        opened = []
        for _ in range(2):
            self.open(html)
            opened.append(self.js("return jamsimView.readyAt"))
        print(f"\n{size / 1e6:.1f} MB trace: jamsim view {written:.2f} s; the page is drawn "
              + ", ".join(f"{t / 1000:.2f}" for t in opened) + " s after navigation", flush=True)
        self.assertGreater(size, 50e6)
        self.assertLess(min(opened), 5000)
        self.assert_no_console_error()
        for f in (trace, html):
            os.remove(f)

    def test_every_shipped_scenario_opens_without_error_and_is_screenshot(self):
        shots = os.path.join(OUT, "screenshots")
        os.makedirs(shots, exist_ok=True)
        for path in sorted(glob.glob(os.path.join(SOURCE, "scenarios", "*.yaml"))):
            name = os.path.basename(path)[:-5]
            with self.subTest(scenario=name):
                _, html = Pages.page(name)
                self.open(html, "#k=5")
                self.js("jamsimView.renderNow()")
                self.browser.save_screenshot(os.path.join(shots, f"{name}.png"))
                self.assert_no_console_error()


if __name__ == "__main__":
    if not JAMSIM or not SOURCE or not OUT:
        print(__doc__)
        sys.exit(2)
    BROWSER = find_browser()
    if "built without the viewer" in jamsim("view", "/dev/null", check=False).stderr:
        skip("this jamsim was built without the viewer (no Node.js at build time)")
    os.makedirs(OUT, exist_ok=True)
    OUT = os.path.abspath(OUT)
    result = unittest.main(argv=[sys.argv[0], "-v", *sys.argv[4:]], exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
