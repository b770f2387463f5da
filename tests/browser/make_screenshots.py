"""The README's screenshots of `rotlab serve` (run by hand, not a test):
docs/images/serve-student-phone.png (390x844, after a wrong and a right answer) and
docs/images/serve-teacher.png (1280x800, a class of eight answering through the API).

usage: make_screenshots.py ROTLAB SOURCE_DIR
"""
import os
import random
import sys
import time

import serve_harness as h

# Answers a class gives (right ones in several forms, the typical mistakes, one unreadable).
ANSWERS = {
    "euler-80": ["70.85, 63.31, -19.15", "-19.15, 63.31, 70.85", "1.2366, 1.1050, -0.3343", "-109.15, -63.31, 160.85"],
    "rx-30": ["1, 0, 0, 0, 0.8660, -0.5, 0, 0.5, 0.8660", "1, 0, 0, 0, 0.8660, 0.5, 0, -0.5, 0.8660"],
    "quat-80": ["0.7660, 0.3711, 0.3711, 0.3711", "0.1736, 0.5686, 0.5686, 0.5686", "0.3711, 0.3711, 0.3711, 0.7660"],
    "compose": ["quat 0.5, 0.5, 0.5, -0.5", "quat 0.5, 0.5, 0.5, 0.5", "a quarter turn"],
    "hamilton": ["5, 0, 8, 1", "5, 2, -6, -5"],
    "is-rotation": ["reflection", "yes"],
    "rotate-vector": ["-2, 1, 3", "2, -1, 3"],
}
def euler_answers():
    """SciPy's angles for 80 deg about (1,1,1) in ZXZ (right) and about (1,2,2) in XYZ in reversed
    order (the intrinsic-extrinsic mix-up)."""
    import numpy as np
    from scipy.spatial.transform import Rotation
    about = lambda axis: Rotation.from_rotvec(np.radians(80) * np.array(axis) / np.linalg.norm(axis))
    return about([1, 1, 1]).as_euler("ZXZ", degrees=True), about([1, 2, 2]).as_euler("XYZ", degrees=True)[::-1]


CLASS = ["Amira Haddad", "Ben Kowalski", "Chen Wei", "Dana Levi", "Emil Sørensen", "Fatou Diallo", "Giulia Rossi", "Hiro Tanaka"]


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    rotlab, source = sys.argv[1], sys.argv[2]
    out = os.path.join(source, "docs", "images")
    server = h.Server(rotlab, os.path.join(source, "examples", "exercises", "lecture.json"))
    random.seed(7)
    driver = None
    try:
        for name in CLASS:
            token = server.join(name)
            for exercise, answers in ANSWERS.items():
                if random.random() < 0.25:
                    continue  # not answered (yet)
                # mostly one try; sometimes a wrong one first, then another
                for answer in random.sample(answers, k=min(len(answers), random.choice([1, 1, 2]))):
                    server.answer(token, exercise, answer)
                    time.sleep(0.06)  # under the 20 answers per second limit

        from selenium.webdriver.common.by import By
        driver = h.make_driver()
        h.emulate(driver, h.PHONE["width"], h.PHONE["height"], mobile=True)
        driver.get(server.student_url)
        h.wait_for(driver, lambda d: d.find_element(By.ID, "name").is_displayed(), "the join form")
        driver.find_element(By.ID, "name").send_keys("Ada Lovelace")
        driver.find_element(By.CSS_SELECTOR, "#join button").click()
        h.wait_for(driver, lambda d: d.find_elements(By.CSS_SELECTOR, "li.exercise"), "the sheet")
        cards = {c.get_attribute("data-exercise"): c for c in driver.find_elements(By.CSS_SELECTOR, "li.exercise")}
        right, wrong = euler_answers()
        for exercise, answer in (("euler-80", right[::-1]), ("euler-80", right), ("euler-80-xyz", wrong)):
            field = cards[exercise].find_element(By.CSS_SELECTOR, "form.answer input")
            field.clear()
            field.send_keys(", ".join(f"{a:.2f}" for a in answer))
            cards[exercise].find_element(By.CSS_SELECTOR, "form.answer button").click()
            time.sleep(0.6)
        h.wait_for(driver, lambda d: "attempt" in cards["euler-80-xyz"].find_element(By.CSS_SELECTOR, ".verdict").text, "a verdict")
        # the whole diagnosis of the second at the bottom, the first's verdict above it
        driver.execute_script("window.scrollTo(0, arguments[0].getBoundingClientRect().bottom + window.scrollY - window.innerHeight + 16)",
                              cards["euler-80-xyz"].find_element(By.CSS_SELECTOR, ".verdict"))
        time.sleep(0.3)
        driver.save_screenshot(os.path.join(out, "serve-student-phone.png"))

        driver.switch_to.new_window("window")
        h.emulate(driver, 1280, 800)
        driver.get(server.teacher_url)
        h.wait_for(driver, lambda d: len(d.find_elements(By.CSS_SELECTOR, "#heat tbody tr")) >= len(CLASS), "the heat map")
        time.sleep(1.5)
        driver.save_screenshot(os.path.join(out, "serve-teacher.png"))
    finally:
        if driver is not None:
            driver.quit()
        server.stop()
    print(f"wrote {out}/serve-student-phone.png and serve-teacher.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
