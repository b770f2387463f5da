"""Browser test of `rotlab serve` (CTest label browser): the real server, headless Chromium.

A student joins on a phone-sized window, answers one exercise wrongly and sees the diagnosis,
then correctly and sees "correct", while the lecturer's page in a second window updates its
heat map cell and live feed without a reload; a student named <img src=x onerror=alert(1)>
shows as text; a reload keeps the student joined. The key is computed here with SciPy from
the exercise's parameters, never taken from the server.

usage: serve_pages_test.py ROTLAB EXERCISES_JSON     (exit 0 pass, 1 fail, 77 skipped)
"""
import json
import os
import sys
import time

import serve_harness as h

EXERCISE = "euler-80"
HOSTILE_NAME = "<img src=x onerror=alert(1)>"
checks = []


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    checks.append(what)
    print(f"ok: {what}", flush=True)


def euler_key(exercises_json, exercise_id):
    """(right, wrong) answers of an axis-angle-to-euler exercise: SciPy's angles of the
    rotation, and the same angles in reversed order (a different rotation, checked here)."""
    import numpy as np
    from scipy.spatial.transform import Rotation
    with open(exercises_json, encoding="utf-8") as f:
        exercise = next(e for e in json.load(f)["exercises"] if e["id"] == exercise_id)
    axis = np.array(exercise["axis"], dtype=float)
    rotation = Rotation.from_rotvec(np.radians(exercise["angle_deg"]) * axis / np.linalg.norm(axis))
    angles_deg = rotation.as_euler(exercise["sequence"], degrees=True)
    reversed_deg = angles_deg[::-1]
    apart_deg = np.degrees((Rotation.from_euler(exercise["sequence"], reversed_deg, degrees=True) * rotation.inv()).magnitude())
    assert apart_deg > 1.0, "the reversed angles must be a different rotation for this test"
    text = lambda a: ", ".join(f"{x:.3f}" for x in a)
    return text(angles_deg), text(reversed_deg)


def hpr_matrix(exercises_json, exercise_id):
    """The orientation of a matrix-to-head-pitch-roll exercise given as "euler yxz h,p,r":
    R = R_z(r) R_x(p) R_y(h), eq. (7), i.e. SciPy's extrinsic 'yxz'."""
    from scipy.spatial.transform import Rotation
    with open(exercises_json, encoding="utf-8") as f:
        exercise = next(e for e in json.load(f)["exercises"] if e["id"] == exercise_id)
    word, sequence, angles = exercise["rotation"].split()
    assert word == "euler" and sequence == "yxz"
    return Rotation.from_euler("yxz", [float(a) for a in angles.split(",")], degrees=True).as_matrix()


def shown_matrix(driver, exercise_id):
    from selenium.webdriver.common.by import By
    rows = card(driver, exercise_id).find_elements(By.CSS_SELECTOR, "table.matrix tr")
    return [[float(td.text.replace("−", "-")) for td in tr.find_elements(By.TAG_NAME, "td")] for tr in rows]


def card(driver, exercise_id):
    from selenium.webdriver.common.by import By
    return next(c for c in driver.find_elements(By.CSS_SELECTOR, "li.exercise") if c.get_attribute("data-exercise") == exercise_id)


def submit_answer(driver, exercise_id, answer):
    from selenium.webdriver.common.by import By
    c = card(driver, exercise_id)
    field = c.find_element(By.CSS_SELECTOR, "form.answer input")
    field.clear()
    field.send_keys(answer)
    c.find_element(By.CSS_SELECTOR, "form.answer button").click()


def verdict(driver, exercise_id, css_class, attempt):
    """The verdict box once it has `css_class` and names the attempt; else None (for wait_for)."""
    from selenium.webdriver.common.by import By
    box = card(driver, exercise_id).find_element(By.CSS_SELECTOR, ".verdict")
    classes = box.get_attribute("class").split()
    return box if css_class in classes and f"attempt {attempt}" in box.text else None


CELL_JS = """
for (const td of document.querySelectorAll('#heat td'))
  if (td.dataset.student === arguments[0] && td.dataset.exercise === arguments[1]) return td.dataset.category;
return null;"""

FEED_JS = """
return [...document.querySelectorAll('#feed li')].map(li => li.textContent);"""


def fits_width(driver):
    return driver.execute_script("return document.documentElement.scrollWidth <= window.innerWidth")


def join_on_page(driver, name):
    from selenium.webdriver.common.by import By
    field = driver.find_element(By.ID, "name")
    field.clear()
    field.send_keys(name)
    driver.find_element(By.CSS_SELECTOR, "#join button").click()


def run(rotlab, exercises):
    from selenium.common.exceptions import NoAlertPresentException
    from selenium.webdriver.common.by import By

    right, wrong = euler_key(exercises, EXERCISE)
    server = h.Server(rotlab, exercises)
    driver = None
    try:
        check(server.student_url.startswith("http://127.0.0.1:") and server.teacher_url.startswith(server.base + "/teacher?token="),
              "rotlab serve printed the student: and teacher: lines")
        server.join("Ada")  # taken before the browser tries it

        driver = h.make_driver()
        student = driver.current_window_handle
        h.emulate(driver, h.PHONE["width"], h.PHONE["height"], mobile=True)
        driver.get(server.student_url)
        h.wait_for(driver, lambda d: d.find_element(By.ID, "name").is_displayed(), "the join form")
        join_on_page(driver, "x" * 65)
        check(h.wait_for(driver, lambda d: "at most 64" in d.find_element(By.ID, "join-error").text, "the too-long message"),
              "a 65-character name is refused in words")
        join_on_page(driver, "Ada")
        check(h.wait_for(driver, lambda d: "taken" in d.find_element(By.ID, "join-error").text, "the name-taken message"),
              "a taken name is refused in words")
        join_on_page(driver, "Ada Lovelace")
        h.wait_for(driver, lambda d: d.find_elements(By.CSS_SELECTOR, "li.exercise"), "the sheet")
        first = card(driver, EXERCISE)
        check(len(first.find_elements(By.CSS_SELECTOR, ".statement sub")) >= 3 and "80°" in first.text,
              "the statement is typeset: R_z(α) as R<sub>z</sub>(α), 80°")
        shown, expected = shown_matrix(driver, "hpr"), hpr_matrix(exercises, "hpr")
        check(len(shown) == 3 and all(abs(shown[i][j] - expected[i][j]) < 1e-5 for i in range(3) for j in range(3)),
              "the orientation matrix of exercise hpr is shown as a 3x3 table, equal to SciPy's R_z(r) R_x(p) R_y(h)")
        check(fits_width(driver), "the sheet at 390 px needs no horizontal scrolling")
        submit_answer(driver, "compose", "a quarter turn")
        check(h.wait_for(driver, lambda d: "Could not read your answer" in card(d, "compose").find_element(By.CSS_SELECTOR, ".verdict").text,
                         "the unreadable message"), "an unreadable answer is explained in words")

        driver.switch_to.new_window("window")
        teacher = driver.current_window_handle
        h.emulate(driver, 1280, 800)
        driver.get(server.teacher_url)
        h.wait_for(driver, lambda d: d.find_elements(By.CSS_SELECTOR, "#heat thead th"), "the heat map")
        check(driver.find_element(By.ID, "join-url").text == server.student_url, "the lecturer's page shows the join link")
        check("token" not in driver.current_url, "the token is gone from the lecturer's address bar")
        driver.execute_script("window.notReloaded = true")

        driver.switch_to.window(student)
        submit_answer(driver, EXERCISE, wrong)
        box = h.wait_for(driver, lambda d: verdict(d, EXERCISE, "bad", 1), "the wrong verdict")
        mistake = box.find_element(By.CSS_SELECTOR, ".mistake").text
        check(mistake != "" and "eq." in box.find_element(By.CSS_SELECTOR, ".equation").text,
              f"the wrong answer shows its diagnosis and equation ({mistake})")
        check(fits_width(driver), "the diagnosis at 390 px needs no horizontal scrolling")

        driver.switch_to.window(teacher)
        category = h.wait_for(driver, lambda d: d.execute_script(CELL_JS, "Ada Lovelace", EXERCISE) not in (None, "none")
                              and d.execute_script(CELL_JS, "Ada Lovelace", EXERCISE), "the heat map cell")
        check(category not in ("correct", "wrong", "unreadable"), f"the heat map cell shows the mistake ({category})")
        check(h.wait_for(driver, lambda d: any("Ada Lovelace" in t and EXERCISE in t and "attempt 1" in t for t in d.execute_script(FEED_JS)),
                         "attempt 1 in the live feed"), "the live feed shows attempt 1")

        driver.switch_to.window(student)
        submit_answer(driver, EXERCISE, right)
        h.wait_for(driver, lambda d: verdict(d, EXERCISE, "ok", 2), "the correct verdict")
        check("Correct" in card(driver, EXERCISE).find_element(By.CSS_SELECTOR, ".verdict").text, "the right answer shows correct, attempt 2")

        driver.switch_to.window(teacher)
        h.wait_for(driver, lambda d: d.execute_script(CELL_JS, "Ada Lovelace", EXERCISE) == "correct", "the cell turning correct")
        h.wait_for(driver, lambda d: any("Ada Lovelace" in t and "attempt 2" in t for t in d.execute_script(FEED_JS)),
                   "attempt 2 in the live feed")
        check(driver.execute_script("return window.notReloaded === true"), "the lecturer's page updated cell and feed without a reload")

        driver.switch_to.window(student)
        driver.refresh()
        h.wait_for(driver, lambda d: verdict(d, EXERCISE, "ok", 2), "the earlier verdict after a reload")
        check(card(driver, EXERCISE).find_element(By.CSS_SELECTOR, "form.answer input").get_attribute("value") == right,
              "a reload keeps the student joined, with the earlier answer and verdict")

        driver.find_element(By.ID, "leave").click()
        leave = h.wait_for(driver, lambda d: d.switch_to.alert, "Leave asks first")
        check("cannot join again" in leave.text, "Leave warns that the name stays taken")
        leave.accept()
        join_on_page(driver, HOSTILE_NAME)
        check(h.wait_for(driver, lambda d: d.find_element(By.ID, "sheet").is_displayed() and d.find_element(By.ID, "who-name").text == HOSTILE_NAME,
                         "the sheet of the hostile name"), "the student page shows the hostile name as text")
        submit_answer(driver, EXERCISE, wrong)
        h.wait_for(driver, lambda d: verdict(d, EXERCISE, "bad", 1), "the hostile student's verdict")

        driver.switch_to.window(teacher)
        h.wait_for(driver, lambda d: d.execute_script(CELL_JS, HOSTILE_NAME, EXERCISE) not in (None, "none"), "the hostile student's row")
        names = driver.execute_script("return [...document.querySelectorAll('#heat tbody th')].map(th => th.textContent)")
        check(HOSTILE_NAME in names, "the lecturer's heat map shows <img src=x onerror=alert(1)> as text")
        h.wait_for(driver, lambda d: any(HOSTILE_NAME in t for t in d.execute_script(FEED_JS)), "the hostile name in the feed")
        downloads = os.path.join(server.folder, "downloads")
        driver.execute_cdp_cmd("Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": downloads})
        driver.find_element(By.ID, "csv").click()
        saved = h.wait_for(driver, lambda d: os.path.exists(os.path.join(downloads, "grades.csv")) and open(os.path.join(downloads, "grades.csv"), encoding="utf-8").read(),
                           "grades.csv in the download folder")
        check(saved == server.text("/api/teacher/grades.csv", server.teacher_token) and HOSTILE_NAME in saved,
              "the grades.csv button saves the server's CSV (fetched with the bearer header)")

        driver.refresh()
        check(h.wait_for(driver, lambda d: d.execute_script(CELL_JS, "Ada Lovelace", EXERCISE) == "correct", "the heat map after a reload"),
              "the lecturer's page survives a reload (the token kept for the tab)")
        driver.find_element(By.ID, "projector").click()
        said = driver.find_elements(By.CSS_SELECTOR, "#feed .said")
        check(said and not any(s.is_displayed() for s in said) and server.teacher_token not in driver.find_element(By.TAG_NAME, "body").text,
              "the projector view shows neither the answers' text nor the token")
        driver.find_element(By.ID, "show-answers").click()
        check(all(s.is_displayed() for s in driver.find_elements(By.CSS_SELECTOR, "#feed .said")), "the answers show on the projector when chosen")
        for handle in (teacher, student):
            driver.switch_to.window(handle)
            try:
                driver.switch_to.alert
                raise AssertionError("an alert opened: a name was run as markup")
            except NoAlertPresentException:
                pass
            check(driver.execute_script("return document.querySelectorAll('img').length") == 0, "no img element in the page")

        problems = [entry["message"] for entry in driver.get_log("browser")
                    if "Content Security Policy" in entry["message"] or "Uncaught" in entry["message"]]
        check(not problems, "no CSP violation and no script error in the console: " + "; ".join(problems))
    finally:
        if driver is not None:
            driver.quit()
        code = server.stop()
    check(code == 0, f"rotlab serve exits 0 on SIGTERM (got {code})")


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    missing = h.missing_tools()
    if missing:
        print(f"skipped: the browser test needs {missing}")
        return h.SKIP
    try:
        import scipy  # noqa: F401
    except ImportError:
        print("skipped: the browser test computes the key with SciPy (Debian package python3-scipy)")
        return h.SKIP
    started = time.monotonic()
    try:
        run(sys.argv[1], sys.argv[2])
    except AssertionError as err:
        print(f"FAILED: {err}")
        print(f"{len(checks)} passed, 1 failed")
        return 1
    print(f"{len(checks)} passed, 0 failed ({time.monotonic() - started:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
