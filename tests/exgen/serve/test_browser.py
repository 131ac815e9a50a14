"""The page in a real Chromium (Debian's chromium and chromedriver, through Selenium), with and
without JavaScript, against a real `exgen serve` process: logging in, right and wrong answers in
each language, the preview and the feedback, a wrong code, another student's page, and the
worked solutions only after the deadline."""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import pytest

from exgen.model.access import access_code
from grader.answers.registry import answer_type

pytestmark = pytest.mark.slow

selenium = pytest.importorskip("selenium")
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support import expected_conditions
from selenium.webdriver.support.ui import WebDriverWait
from serve_live import bench

CHROMEDRIVER = Path("/usr/bin/chromedriver")
TOKEN = "browser-test-token"


@pytest.fixture(scope="module")
def site(generated, tmp_path_factory):
    out = tmp_path_factory.mktemp("browser") / "out"
    shutil.copytree(generated, out)
    port = bench.free_port()
    proc = bench.start_server(out, port, token=TOKEN, rate_limit=True)
    key = json.loads((out / "key.json").read_text(encoding="utf-8"))
    secret = json.loads((out / "access.json").read_text(encoding="utf-8"))["secret"]
    yield {"url": f"http://127.0.0.1:{port}", "key": key, "secret": secret}
    bench.stop_server(proc)


def _driver(tmp_path_factory, javascript: bool):
    if not CHROMEDRIVER.exists():
        pytest.skip("Debian's chromium-driver is not installed (.ci/run installs it)")
    options = webdriver.ChromeOptions()
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run",
                 "--disable-dev-shm-usage",
                 f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        options.add_argument(flag)
    options.binary_location = "/usr/bin/chromium"
    if not javascript:
        options.add_experimental_option(
            "prefs", {"profile.managed_default_content_settings.javascript": 2})
    driver = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=options)
    driver.set_page_load_timeout(120)
    return driver


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    driver = _driver(tmp_path_factory, javascript=True)
    yield driver
    driver.quit()


@pytest.fixture(scope="module")
def plain_browser(tmp_path_factory):
    driver = _driver(tmp_path_factory, javascript=False)
    yield driver
    driver.quit()


def click_and_load(driver, element):
    """Click something that loads a new page, and wait until that page has loaded."""
    old = driver.find_element(By.TAG_NAME, "html")
    element.click()
    WebDriverWait(driver, 20).until(expected_conditions.staleness_of(old))
    wait_for(driver, lambda d: d.execute_script("return document.readyState") == "complete")


def log_in(driver, site, student, lang, code=None):
    driver.delete_all_cookies()
    driver.get(site["url"] + "/login")
    driver.find_element(By.ID, "student").send_keys(student)
    driver.find_element(By.ID, "code").send_keys(code or access_code(site["secret"], student))
    driver.find_element(By.CSS_SELECTOR, f'#lang option[value="{lang}"]').click()
    click_and_load(driver, driver.find_element(By.ID, "login"))


def wait_for(driver, condition, timeout=20):
    return WebDriverWait(driver, timeout).until(lambda d: condition(d))


def question(site, student, wanted_type="number"):
    specs = site["key"]["students"][student]["answers"]
    return next((qid, s) for qid, s in sorted(specs.items()) if s["type"] == wanted_type)


def form_of(driver, qid):
    return driver.find_element(By.ID, f"q-{qid}")


def test_a_wrong_code_does_not_log_in(browser, site):
    log_in(browser, site, "s001", "en", code="AAAAA-AAAAA")
    assert browser.find_element(By.ID, "message").text == "Wrong student id or access code."
    log_in(browser, site, "s001", "en", code=access_code(site["secret"], "s002"))
    assert "Wrong" in browser.find_element(By.ID, "message").text


@pytest.mark.parametrize("lang, understood, right, wrong", [
    ("en", "Understood:", "right", "wrong"), ("pt", "Entendi:", "certa", "errada")])
def test_with_javascript_preview_follows_typing_and_check_does_not_reload(
        browser, site, lang, understood, right, wrong):
    log_in(browser, site, "s001", lang)
    assert browser.current_url.endswith("/s/s001")
    assert browser.find_elements(By.TAG_NAME, "math")
    qid, spec = question(site, "s001")
    wait_for(browser, lambda d: d.execute_script("return document.documentElement.dataset.live"))
    browser.execute_script("window.notReloaded = true")
    form = form_of(browser, qid)
    field = form.find_element(By.CLASS_NAME, "field")
    field.clear()
    field.send_keys("98765")
    preview = form.find_element(By.CSS_SELECTOR, "output.preview")
    wait_for(browser, lambda d: preview.text.startswith(understood))
    form.find_element(By.CLASS_NAME, "check-button").click()
    verdict = form.find_element(By.CLASS_NAME, "verdict")
    wait_for(browser, lambda d: wrong in verdict.text)
    field.clear()
    field.send_keys(answer_type(spec["type"]).typed_text(spec, lang))
    form.find_element(By.CLASS_NAME, "check-button").click()
    wait_for(browser, lambda d: right in verdict.text)
    assert browser.execute_script("return window.notReloaded") is True
    assert str(spec["expected"]) not in verdict.text.replace(field.get_attribute("value"), "")
    items = form.find_elements(By.CSS_SELECTOR, ".attempts li")
    assert [i.get_attribute("class") for i in items[-2:]] == ["wrong", "right"]


@pytest.mark.parametrize("lang, understood, right, wrong", [
    ("en", "Understood:", "right", "wrong"), ("pt", "Entendi:", "certa", "errada")])
def test_without_javascript_the_preview_and_check_buttons_post_the_page(
        plain_browser, site, lang, understood, right, wrong):
    driver = plain_browser
    log_in(driver, site, "s002", lang)
    qid, spec = question(site, "s002")
    form = form_of(driver, qid)
    form.find_element(By.CLASS_NAME, "field").send_keys("7.5")
    click_and_load(driver, form.find_element(By.CLASS_NAME, "preview-button"))
    form = form_of(driver, qid)
    assert form.find_element(By.CSS_SELECTOR, "output.preview").text.startswith(understood)
    click_and_load(driver, form.find_element(By.CLASS_NAME, "check-button"))
    assert wrong in form_of(driver, qid).find_element(By.CLASS_NAME, "verdict").text
    field = form_of(driver, qid).find_element(By.CLASS_NAME, "field")
    field.clear()
    field.send_keys(answer_type(spec["type"]).typed_text(spec, lang))
    click_and_load(driver, form_of(driver, qid).find_element(By.CLASS_NAME, "check-button"))
    assert right in form_of(driver, qid).find_element(By.CLASS_NAME, "verdict").text


def test_another_students_page_cannot_be_opened(browser, site):
    log_in(browser, site, "s001", "en")
    for path in ("/s/s002", "/s/s002/solutions", "/s/nobody"):
        browser.get(site["url"] + path)
        assert "not yours" in browser.find_element(By.ID, "message").text
        assert "s002" not in browser.find_element(By.TAG_NAME, "main").text.replace(path, "")


def test_solutions_appear_only_after_the_deadline(browser, site):
    log_in(browser, site, "s001", "en")
    assert not browser.find_elements(By.ID, "solutions")
    browser.get(site["url"] + "/s/s001/solutions")
    assert "after the deadline" in browser.find_element(By.ID, "message").text
    browser.delete_all_cookies()
    browser.get(site["url"] + "/instructor")
    browser.find_element(By.ID, "token").send_keys(TOKEN)
    click_and_load(browser, browser.find_element(By.ID, "login"))
    past = time.strftime("%Y-%m-%dT%H:%M", time.gmtime(time.time() - 3600))
    browser.execute_script("document.getElementById('deadline').value = arguments[0]", past)
    click_and_load(browser, browser.find_element(By.ID, "save"))
    assert browser.find_element(By.ID, "deadline").get_attribute("value") == past
    assert browser.find_elements(By.CSS_SELECTOR, "table.stats svg")
    log_in(browser, site, "s001", "en")
    click_and_load(browser, browser.find_element(By.ID, "solutions"))
    assert "Answer:" in browser.find_element(By.TAG_NAME, "main").text
