#include "reports/claims_page.h"

#include <filesystem>
#include <sstream>

#include "data/atomic_file.h"
#include "reports/html_text.h"
#include "reports/number_format.h"

namespace cmerl {

namespace fs = std::filesystem;

namespace {


// The figure's sections in index.html, or the index itself when no experiment draws it.
std::string FigureLinks(const std::string& figure, const FigureExperiments& figures) {
  const auto it = figures.find(figure);
  if (it == figures.end() || it->second.empty())
    return "<a href='index.html'>" + Html(figure) + "</a>";
  std::string out;
  for (const auto& id : it->second)
    out += (out.empty() ? "" : ", ") + std::string("<a href='index.html#") + Html(id) + "'>" +
           Html(id) + "</a>";
  return Html(figure) + ": " + out;
}

std::string CellTable(const ClaimResult& r) {
  std::ostringstream o;
  o << "<details><summary>" << r.cells.size() << " cells: " << Html(ClaimCellsText(r))
    << " (Holm at α " << Significant(LookAlpha(r.spec->alpha), 3)
    << ")</summary><table><tr><th>better</th><th>than</th><th>seeds</th><th>oriented mean "
       "difference ["
    << LookConfidenceText(r.spec->alpha) << "]</th><th>p</th><th>verdict</th></tr>";
  for (const auto& c : r.cells) {
    o << "<tr><td>" << Html(c.a) << "</td><td>" << Html(c.b) << "</td><td>" << c.t.n
      << "</td><td>";
    if (c.t.n > 0) o << Fixed(c.t.mean, 2);
    if (c.t.n > 1) o << " [" << Fixed(c.t.lower, 2) << ", " << Fixed(c.t.upper, 2) << "]";
    o << "</td><td>" << (c.t.n > 1 ? Significant(c.t.p, 3) : "") << "</td><td class='"
      << VerdictName(c.verdict) << "'>" << VerdictName(c.verdict) << "</td></tr>";
  }
  o << "</table></details>";
  return o.str();
}

}  // namespace

bool WriteClaimsPages(const std::vector<ClaimResult>& results,
                      const std::vector<UntestedClaim>& untested,
                      const FigureExperiments& figures, const std::string& reports_dir,
                      std::string* error) {
  std::ostringstream o;
  o << "<!doctype html><html><head><meta charset='utf-8'><title>cmerl: the thesis's claims"
       "</title><style>body{font-family:sans-serif;max-width:1400px;margin:auto}table{"
       "border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:"
       "top}.holds{color:green}.fails{color:#b00}.undecided{color:#777}</style></head><body>"
       "<h1>The thesis's claims</h1><p><a href='index.html'>Back to the report</a> · "
       "<a href='claims.csv'>claims.csv</a></p><p><b>"
    << results.size() << " claims: " << VerdictCounts(results)
    << ".</b> Each claim names its runs, statistic, test and α before any result is "
       "read. The estimate is the run's statistic, or the difference of two runs paired by "
       "seed, with its Student-t interval at the level that decides it ("
    << LookConfidenceText(0.05) << ": α = 0.05 split over the " << kLooks
    << " looks at 5, 10, 15 and 20 seeds); a grid claim shows its weakest cell (a failed "
       "one, the weakest cell that fails it) and is decided cell by cell with Holm's "
       "correction. A claim holds when the interval excludes "
       "what contradicts it, fails when it excludes the claim, and is undecided otherwise or "
       "below "
    << kMinSeedsForVerdict << " seeds. <i>Needs</i>: the seeds that would decide it if its "
       "mean and spread stayed as observed (at most "
    << kMaxSeeds
    << ").</p><table><tr><th>claim</th><th>thesis</th><th>figure</th><th>verdict</th><th>"
       "seeds</th><th>estimate [" << LookConfidenceText(0.05)
    << "]</th><th>needs</th><th>what is tested</th></tr>\n";
  for (const auto& r : results) {
    const ClaimSpec& c = *r.spec;
    o << "<tr id='" << Html(c.id) << "'><td><code>" << Html(c.id) << "</code></td><td>§"
      << Html(c.section) << ": “" << Html(c.words) << "”"
      << (c.note.empty() ? "" : "<br><small>" + Html(c.note) + "</small>") << "</td><td>"
      << FigureLinks(c.figure, figures) << "</td><td class='" << VerdictName(r.verdict)
      << "'><b>" << VerdictName(r.verdict) << "</b>"
      << (r.reason.empty() ? "" : "<br><small>" + Html(r.reason) + "</small>") << "</td><td>"
      << r.seeds << "</td><td>" << Html(ClaimEstimateText(r)) << "</td><td>"
      << Html(ClaimSeedsNeededText(r)) << "</td><td>" << Html(ClaimTestText(c))
      << (r.cells.size() > 1 ? CellTable(r) : "") << "</td></tr>\n";
  }
  o << "</table>\n";
  if (!untested.empty()) {
    o << "<h2>Claims no test here decides</h2><table><tr><th>claim</th><th>thesis</th><th>why"
         "</th></tr>\n";
    for (const auto& u : untested)
      o << "<tr id='" << Html(u.id) << "'><td><code>" << Html(u.id) << "</code></td><td>§"
        << Html(u.section) << ": “" << Html(u.words) << "”</td><td>" << Html(u.reason)
        << "</td></tr>\n";
    o << "</table>\n";
  }
  o << kBrokenImagesScript << "</body></html>\n";
  const fs::path dir(reports_dir);
  return WriteFileAtomically((dir / "claims.html").string(), o.str(), error) &&
         WriteFileAtomically((dir / "claims.csv").string(), ClaimsCsv(results), error);
}

}  // namespace cmerl
