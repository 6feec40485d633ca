// `spinfin report DIR` (issue 30): one self-contained HTML page per output folder, on a reduced
// nested lock-in study (2 x 2 designs x 8 draws of configs/studies/lock-in-probability.json) and
// a reduced certified fin sizing (configs/optimize/fin-sizing-certified.json at a 20 % target):
//  - the answer paragraph carries the folder's own counts and the certificate's numbers, the
//    validity table the per-outcome status counts, one embedded PNG per picture `spinfin plot`
//    draws, a relative link to each CSV that resolves from where the page was written;
//  - a hostile study name is text, not markup; the same folder gives the same bytes, on one core
//    too (the pictures are drawn on forked workers; `spinfin plot`'s files likewise);
//  - a folder that is none of the kinds, --paper with DIR, a non-HTML --out: exit 2, nothing written;
//  - headless Chromium opens both pages offline: no console message, no request outside the
//    file (checked against a control page that makes both), a screenshot that is not blank.
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/png.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

// The reduced study and optimization, each run once per test process (ctest runs every test in
// its own), only for the tests that read them.
struct Folders {
  TempDir root{"report-html"};
  fs::path study = root.path() / "lip", optimization = root.path() / "opt";
  std::string error;
  bool studied = false, optimized = false;

  void need_study() {
    if (studied) return;
    studied = true;
    json doc = json::parse(slurp(source_path("configs/studies/lock-in-probability.json")));
    doc["base"] = source_path("configs/scenarios/paper-blunt-fixed-cant.json");
    doc["parameters"][0]["values"] = json::array({2, 4});
    doc["parameters"][1]["values"] = json::array({1, 8});
    doc["design"]["inner"]["samples"] = 8;
    // Fewer outputs (and so pictures), each outcome with its validity column.
    doc["outputs"] = json::array({"lock_in", "lock_in_time_s", "lock_in_status", "lock_in_margin",
                                  "lock_in_margin_status", "alpha_divergence", "alpha_divergence_status"});
    write_text(root.path() / "lip.json", doc.dump());
    const CliResult r = run_cli("study " + (root / "lip.json") + " --out " + study.string() + " --threads 2 --quiet");
    if (r.exit_code != 0) error += "study: " + r.err;
  }
  void need_optimization() {
    if (optimized) return;
    optimized = true;
    json opt = json::parse(slurp(source_path("configs/optimize/fin-sizing-certified.json")));
    opt["base"] = source_path("configs/scenarios/rvrtv-uncontrolled.json");
    for (json& c : opt["constraints"])
      if (c.contains("probability_max")) c["probability_max"] = 0.2;
    opt["samples"]["design"]["samples"] = 16;
    opt["chance"]["stages"] = json::array({16});
    opt["chance"]["certificate"]["samples"] = 40;
    opt["chance"]["certificate"]["max_samples"] = 120;
    opt["stop"]["max_evaluations"] = 3;
    write_text(root.path() / "opt.json", opt.dump());
    const CliResult r = run_cli("optimize " + (root / "opt.json") + " --out " + optimization.string() + " --threads 2 --quiet");
    if (r.exit_code != 0) error += "optimize: " + r.err;
  }
};

Folders& folders() {
  static Folders f;
  return f;
}

const Folders& with_study() {
  folders().need_study();
  return folders();
}

const Folders& with_optimization() {
  folders().need_optimization();
  return folders();
}

// A two-row study folder written by hand (as `spinfin study` writes one), named `name`.
fs::path hand_written_study(const fs::path& dir, const std::string& name, const std::string& description) {
  fs::create_directories(dir);
  json record = {{"spinfin_version", "0.1.0"}, {"study_hash", "fnv1a64:0000000000000000"},
                 {"study", {{"name", name}, {"description", description}, {"kind", "cone"},
                            {"parameters", json::array({{{"path", "mach"}, {"values", {2, 3}}}})},
                            {"outputs", json::array({"shock_angle_deg"})}}}};
  write_text(dir / "study.json", record.dump());
  write_text(dir / "results.csv", "sample,mach,shock_angle_deg,status,message\n0,2,30.5,ok,\n1,3,21.2,ok,\n");
  return dir;
}

// A CSV file as columns of strings (the study's files quote no cell).
std::map<std::string, std::vector<std::string>> columns_of(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::map<std::string, std::vector<std::string>> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; k < header.size(); ++k) {
      if (!std::getline(row, cell, ',')) cell.clear();
      out[header[k]].push_back(cell);
    }
  }
  return out;
}

int count_of(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string section(const std::string& page, const std::string& id) {
  const auto start = page.find("<section id=\"" + id + "\"");
  const auto end = page.find("</section>", start);
  return start == std::string::npos ? std::string() : page.substr(start, end - start);
}

// RFC 4648 base64 (the data: URIs of the pictures).
std::string base64_decoded(const std::string& text) {
  std::string out;
  int bits = 0, value = 0;
  for (char c : text) {
    int d = c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26 : c >= '0' && c <= '9' ? c - '0' + 52
          : c == '+' ? 62 : c == '/' ? 63 : -1;
    if (d < 0) continue;
    value = (value << 6) | d;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

// The embedded pictures of a page, each decoded and written beside it.
std::vector<PngImage> embedded_pngs(const std::string& page, const fs::path& scratch) {
  std::vector<PngImage> out;
  const std::string marker = "src=\"data:image/png;base64,";
  for (auto at = page.find(marker); at != std::string::npos; at = page.find(marker, at + 1)) {
    const auto start = at + marker.size();
    const std::string png = base64_decoded(page.substr(start, page.find('"', start) - start));
    const fs::path file = scratch / ("picture-" + std::to_string(out.size()) + ".png");
    write_text(file, png);
    out.push_back(read_png(file));
  }
  return out;
}

TEST(CliReportHtml, StudyPageAnswersFromTheFolderAndEmbedsEveryPicture) {
  const Folders& f = with_study();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const CliResult r = run_cli("report " + f.study.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = f.study / "report.html";
  EXPECT_EQ(lines_of(r.out), std::vector<std::string>{out.string()});
  const std::string page = slurp(out);

  // The answer: the lock-in count over every flight, from summary.csv.
  auto summary = columns_of(f.study / "summary.csv");
  long locked = 0, flown = 0;
  for (std::size_t i = 0; i < summary["lock_in_count"].size(); ++i) {
    locked += std::stol(summary["lock_in_count"][i]);
    flown += std::stol(summary["inner_samples"][i]);
  }
  ASSERT_EQ(flown, 32);
  const std::string answer = section(page, "answer");
  EXPECT_THAT(answer, HasSubstr("<p class=\"answer\">P(lock_in) over the 4 designs (fin_count × cant_deg, 8 draws each"));
  EXPECT_THAT(answer, HasSubstr(std::to_string(locked) + " of 32 flights had lock_in."));

  // Validity: per outcome status column, its ok count from results.csv.
  auto results = columns_of(f.study / "results.csv");
  for (const char* column : {"status", "lock_in_status", "alpha_divergence_status"}) {
    const auto& cells = results[column];
    ASSERT_EQ(cells.size(), 32u) << column;
    long ok = 0;
    for (const auto& c : cells) ok += c == "ok";
    EXPECT_THAT(section(page, "validity"), HasSubstr(std::string("<td>") + column + "</td><td class=\"num\">32</td>" +
                                                     "<td class=\"num\">" + std::to_string(ok) + "</td>"));
  }

  // One embedded picture per figure `spinfin plot` draws for the folder, each a real image.
  const CliResult plot = run_cli("plot " + f.study.string() + " --out " + (f.root / "plot/plot.png"));
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  const auto figures = lines_of(plot.out).size();
  EXPECT_GE(figures, 3u);
  // (`spinfin plot` on one core writes the same files as on its forked workers: each caption its own.)
  const CliResult plot_one_core = run_command("taskset -c 0 " + std::string(SPINFIN_EXE) + " plot " + f.study.string() +
                                              " --out " + (f.root / "plot-one-core/plot.png"));
  ASSERT_EQ(plot_one_core.exit_code, 0) << plot_one_core.err;
  for (const auto& file : lines_of(plot.out)) {
    const fs::path one = f.root.path() / "plot-one-core" / fs::path(file).filename();
    EXPECT_EQ(slurp(one), slurp(file)) << one;
  }
  const auto pngs = embedded_pngs(page, f.root.path());
  EXPECT_EQ(pngs.size(), figures);
  EXPECT_EQ(count_of(page, "<img "), static_cast<int>(figures));
  for (const auto& png : pngs) {
    EXPECT_GT(png.width, 200u);
    EXPECT_GT(png.height, 150u);
  }
  // The worst draw of each design and the command that re-flies it.
  EXPECT_THAT(page, HasSubstr("spinfin sample " + f.study.string() + " --index " + summary["worst_sample"][0]));
  // Self-contained: no address but data: pictures and relative links to the folder's files.
  EXPECT_THAT(page, Not(HasSubstr("http:")));
  EXPECT_THAT(page, Not(HasSubstr("https:")));
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  EXPECT_THAT(page, HasSubstr("<a href=\"results.csv\">results.csv</a>"));
  EXPECT_THAT(page, HasSubstr("<a href=\"summary.csv\">summary.csv</a>"));
  EXPECT_THAT(section(page, "provenance"), HasSubstr(json::parse(slurp(f.study / "study.json"))["study_hash"].get<std::string>()));

  // Elsewhere (--out), the links lead back to the same files; the same folder gives the same bytes.
  const fs::path elsewhere = f.root.path() / "pages" / "lip.html";
  ASSERT_EQ(run_cli("report " + f.study.string() + " --out " + elsewhere.string()).exit_code, 0);
  const std::string moved = slurp(elsewhere);
  EXPECT_THAT(moved, HasSubstr("<a href=\"../lip/results.csv\">results.csv</a>"));
  EXPECT_TRUE(fs::exists(elsewhere.parent_path() / "../lip/results.csv"));
  // Again on one core (the pictures are drawn on forked workers where there are more): the same bytes.
  const CliResult one_core = run_command("taskset -c 0 " + std::string(SPINFIN_EXE) + " report " + f.study.string());
  ASSERT_EQ(one_core.exit_code, 0) << one_core.err;
  EXPECT_EQ(slurp(out), page) << "not the same bytes";
}

TEST(CliReportHtml, OptimizationPageStatesTheDesignAndItsCertificate) {
  const Folders& f = with_optimization();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const CliResult r = run_cli("report " + f.optimization.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(f.optimization / "report.html");
  const json best = json::parse(slurp(f.optimization / "best.json"));
  const json& cert = best["certificate"];
  ASSERT_TRUE(cert["certified"].get<bool>());
  char bound[128];
  std::snprintf(bound, sizeof bound, "P(failure) ≤ %.3g %% at 95 %% confidence", 100 * cert["upper_bound"].get<double>());
  char area[128];
  std::snprintf(area, sizeof area, "The smallest fin_area_m2: %.4g m² at fin_area_fraction_each",
                best["best"]["objective"].get<double>());
  const std::string answer = section(page, "answer");
  EXPECT_THAT(answer, HasSubstr(area));
  EXPECT_THAT(answer, HasSubstr("Certificate: " + std::to_string(cert["failures"].get<int>()) + " of " +
                                std::to_string(cert["fresh_samples"].get<int>()) + " fresh flights failed"));
  EXPECT_THAT(answer, HasSubstr(bound));
  EXPECT_THAT(answer, HasSubstr("target 20 %: certified."));
  EXPECT_THAT(page, HasSubstr("<h3 id=\"certificate\">"));
  // Each design variable against its bounds; each constraint against its bound.
  EXPECT_THAT(page, HasSubstr("<td>cant_deg</td><td class=\"num\">5</td><td class=\"num\">0.5</td><td class=\"num\">5</td>"));
  EXPECT_THAT(page, HasSubstr("on the upper bound"));
  EXPECT_THAT(page, HasSubstr("<td>chance_max_fin_normal_force_N</td>"));
  EXPECT_THAT(page, HasSubstr("≤ 350"));
  // Validity of the fresh flights, from certificate-samples.csv.
  auto fresh = columns_of(f.optimization / "certificate-samples.csv");
  long ok = 0;
  for (const auto& c : fresh["lock_in_status"]) ok += c == "ok";
  EXPECT_THAT(section(page, "validity"), HasSubstr("<td>lock_in_status</td><td class=\"num\">40</td><td class=\"num\">" +
                                                   std::to_string(ok) + "</td>"));
  EXPECT_EQ(embedded_pngs(page, f.root.path()).size(), 1u);
}

TEST(CliReportHtml, FlightPageAnswersFromItsSummary) {
  TempDir dir("report-html-fly");
  const fs::path fly = dir.path() / "rvrtv";
  ASSERT_EQ(run_cli("fly " + source_path("configs/scenarios/rvrtv-uncontrolled.json") + " --out " + fly.string()).exit_code, 0);
  const CliResult r = run_cli("report " + fly.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(fly / "report.html");
  const json summary = json::parse(slurp(fly / "summary.json"));
  ASSERT_TRUE(summary["lock_in"].get<bool>());
  char locks[160];
  std::snprintf(locks, sizeof locks, "<p class=\"answer\">Locks in at %.4g s (decided in valid flow; margin %.3g)",
                summary["lock_in_time_s"].get<double>(), summary["lock_in_margin"].get<double>());
  EXPECT_THAT(section(page, "answer"), HasSubstr(locks));
  EXPECT_THAT(section(page, "validity"), HasSubstr("<td>lock_in_status</td><td>ok</td>"));
  EXPECT_EQ(embedded_pngs(page, dir.path()).size(), 1u);
}

TEST(CliReportHtml, AHostileStudyNameIsTextNotMarkup) {
  TempDir dir("report-html-hostile");
  const fs::path folder = hand_written_study(dir.path() / "hostile", "<script>alert(1)</script>",
                                             "\"><img src=x onerror=alert(2)>");
  const CliResult r = run_cli("report " + folder.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(folder / "report.html");
  EXPECT_THAT(page, HasSubstr("<title>spinfin report: &lt;script&gt;alert(1)&lt;/script&gt; (study)</title>"));
  EXPECT_THAT(page, HasSubstr("&quot;&gt;&lt;img src=x onerror=alert(2)&gt;"));
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  EXPECT_THAT(page, Not(HasSubstr("<img src=x")));
  // Without outcomes the answer is the outputs' range, from results.csv.
  EXPECT_THAT(section(page, "answer"), HasSubstr("shock_angle_deg from 21.2 at mach 3 to 30.5 at mach 2."));
}

TEST(CliReportHtml, RefusesWhatIsNotAnOutputFolderAndNonHtmlOutputs) {
  TempDir dir("report-html-refused");
  fs::create_directories(dir.path() / "empty");
  CliResult r = run_cli("report " + (dir / "empty"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("DIR " + (dir / "empty")));
  for (const char* kind : {"a study folder", "an optimization folder", "a flight folder"}) EXPECT_THAT(r.err, HasSubstr(kind));
  EXPECT_FALSE(fs::exists(dir.path() / "empty/report.html"));
  r = run_cli("report " + (dir / "missing"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no such folder"));
  r = run_cli("report --paper " + (dir / "empty"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--paper"));
  const fs::path study = hand_written_study(dir.path() / "study", "two Mach numbers", "");
  r = run_cli("report " + study.string() + " --out " + (dir / "report.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out"));
  EXPECT_FALSE(fs::exists(dir.path() / "report.txt"));
  // A link as the output is refused and its target left as it was.
  write_text(dir.path() / "target.html", "kept");
  fs::create_symlink(dir.path() / "target.html", dir.path() / "link.html");
  r = run_cli("report " + study.string() + " --out " + (dir / "link.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(slurp(dir.path() / "target.html"), "kept");
}

// ---- in a real browser ------------------------------------------------------------------------

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const CliResult r = run_command(std::string("command -v ") + name);
    if (r.exit_code == 0 && !r.out.empty()) return lines_of(r.out)[0];
  }
  return "";
}

struct Browsed {
  int exit_code = -1;
  std::string dom, log;
  std::vector<std::string> page_requests;  // URLs the page asked for (network log)
  PngImage screenshot;
};

// Opens `page` offline (every host name unresolvable), as root needs it (--no-sandbox), with a
// fresh profile; the DOM after loading, the console on stderr, the network log and a screenshot.
Browsed browse(const std::string& browser, const fs::path& page, const fs::path& scratch) {
  const fs::path shot = scratch / (page.stem().string() + "-screenshot.png");
  const fs::path net = scratch / (page.stem().string() + "-net.json");
  const fs::path profile = scratch / (page.stem().string() + "-profile");
  const CliResult r = run_command(
      "timeout 120 " + browser + " --headless=new --no-sandbox --disable-gpu --no-first-run --disable-extensions"
      " --disable-background-networking --disable-component-update --disable-sync --disable-default-apps"
      " --user-data-dir=" + profile.string() + " --enable-logging=stderr --v=0 '--host-resolver-rules=MAP * ~NOTFOUND'"
      " --window-size=1280,2000 --log-net-log=" + net.string() + " --screenshot=" + shot.string() +
      " --dump-dom file://" + page.string());
  Browsed b;
  b.exit_code = r.exit_code;
  b.dom = r.out;
  b.log = r.err;
  b.screenshot = read_png(shot);
  // Requests made for the page carry its (file://) network isolation key; the browser's own
  // background requests carry none. The log may lack its closing brackets if cut short.
  std::string text = fs::exists(net) ? slurp(net) : std::string();
  json log = json::parse(text, nullptr, false);
  if (log.is_discarded()) log = json::parse(text + "]}", nullptr, false);
  if (log.is_object() && log.contains("events"))
    for (const json& e : log["events"]) {
      const json& p = e.value("params", json::object());
      if (p.contains("url") && p.contains("network_isolation_key") &&
          p["network_isolation_key"].get<std::string>().rfind("file://", 0) == 0)
        b.page_requests.push_back(p["url"].get<std::string>());
    }
  return b;
}

std::vector<std::string> console_lines(const std::string& log) {
  std::vector<std::string> out;
  for (const auto& line : lines_of(log))
    if (line.find("CONSOLE") != std::string::npos) out.push_back(line);
  return out;
}

std::vector<std::string> outside_requests(const Browsed& b) {
  std::vector<std::string> out;
  for (const auto& url : b.page_requests)
    if (url.rfind("file:", 0) != 0 && url.rfind("data:", 0) != 0) out.push_back(url);
  return out;
}

// How many pixels differ from white: a page that rendered text, tables and pictures.
std::size_t inked_pixels(const PngImage& image) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    n += image.rgba[i] < 200 || image.rgba[i + 1] < 200 || image.rgba[i + 2] < 200;
  return n;
}

TEST(CliReportHtml, ChromiumOpensStudyAndOptimizationPagesOffline) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed (tools/setup.sh installs it): the report was not opened in a browser";
  with_study();
  const Folders& f = with_optimization();
  ASSERT_TRUE(f.error.empty()) << f.error;
  TempDir scratch("report-html-browser");

  // The detectors first: a page that logs to the console and asks the network for an image.
  write_text(scratch.path() / "control.html",
             "<!DOCTYPE html><html><body><p>control</p><img src=\"http://example.invalid/x.png\">"
             "<script>console.error('control')</script></body></html>");
  const Browsed control = browse(browser, scratch.path() / "control.html", scratch.path());
  ASSERT_EQ(control.exit_code, 0) << control.log;
  EXPECT_FALSE(console_lines(control.log).empty()) << "the console check would miss an error";
  EXPECT_EQ(outside_requests(control), std::vector<std::string>{"http://example.invalid/x.png"})
      << "the network check would miss a request";

  for (const fs::path& folder : {f.study, f.optimization}) {
    ASSERT_EQ(run_cli("report " + folder.string()).exit_code, 0);
    const fs::path page = folder / "report.html";
    const std::string html = slurp(page);
    const Browsed b = browse(browser, page, scratch.path());
    ASSERT_EQ(b.exit_code, 0) << b.log;
    EXPECT_TRUE(console_lines(b.log).empty()) << folder << ": " << console_lines(b.log)[0];
    EXPECT_TRUE(outside_requests(b).empty()) << folder << ": " << outside_requests(b)[0];
    // The DOM as the browser built it: the answer, the pictures with their data, the certificate.
    EXPECT_THAT(b.dom, HasSubstr("<p class=\"answer\">"));
    EXPECT_EQ(count_of(b.dom, "<img src=\"data:image/png;base64,"), count_of(html, "<img "));
    EXPECT_GE(count_of(b.dom, "<img src=\"data:image/png;base64,"), 1);
    if (folder == f.optimization) {
      EXPECT_THAT(b.dom, HasSubstr("<h3 id=\"certificate\">"));
      EXPECT_THAT(b.dom, HasSubstr(" of 40 fresh flights failed"));
    } else {
      EXPECT_THAT(b.dom, HasSubstr("flights had lock_in."));
    }
    // The screenshot: 1280 x 2000 and far from blank (text and tables: ~140,000 pixels not
    // white), with the inline style applied under the page's Content-Security-Policy: the
    // answer's 4-pixel bar in C0 blue, 4 x 60 pixels or more.
    ASSERT_EQ(b.screenshot.width, 1280u) << folder;
    ASSERT_EQ(b.screenshot.height, 2000u) << folder;
    EXPECT_GT(inked_pixels(b.screenshot), 20000u) << folder;
    EXPECT_GT(pixels_of_colour(b.screenshot, "#1f77b4", 10), 200u) << folder;
  }
}

}  // namespace
}  // namespace spinfin::test
