// ---- threshold experiments: their fitted curves and thresholds ---------------------------
// (kinds/threshold/report/threshold_view.js, spliced into dashboard/src/dashboard_page.html by
// dashboard/CMakeLists.txt)

// 5 significant digits, as `results` prints an estimate.
function precise(value) { return value === null || value === undefined ? "-" : Number(value.toPrecision(5)).toString(); }

// The estimate, or where it is pinned when the row says so ("range": "below" / "above": the
// estimate sits at an end of its edge's part of the stimulus range).
function thresholdEstimate(row, threshold) {
  // As `bikeofc results` prints it: the interval's far end bounds a threshold that may lie
  // beyond the range.
  if (row.range === "below") return "below " + precise(row.interval_high);
  if (row.range === "above") return "above " + precise(row.interval_low);
  return precise(row.estimate);
}

function gridAxes(experiment) { return experiment.axes.filter(a => a !== experiment.threshold.stimulus); }

// A stimulus axis on [low, high], linear or log, onto [left, left + width] pixels.
function stimulusScale(threshold, left, width) {
  const log = threshold.scale === "log";
  const f = log ? Math.log : (x => x);
  const a = f(threshold.low), b = f(threshold.high);
  const ticks = [];
  if (log) {
    for (let decade = Math.floor(Math.log10(threshold.low)); decade <= Math.ceil(Math.log10(threshold.high)); ++decade)
      for (const m of [1, 2, 5]) {
        const t = Number((m * Math.pow(10, decade)).toPrecision(12));
        if (t >= threshold.low * (1 - 1e-12) && t <= threshold.high * (1 + 1e-12)) ticks.push(t);
      }
  }
  // A range within a decade or two: the linear ticks, placed on the log axis.
  if (ticks.length < 3) ticks.splice(0, ticks.length, ...niceTicks(threshold.low, threshold.high, 6));
  return {position: x => left + (f(x) - a) / (b - a) * width, ticks};
}

// One panel per grid point: the trials binned by level (the fraction that skid, its Wilson
// 95% interval, marker area by trials), each edge's fitted curve, its threshold with the
// credible interval at the target, and the target.
function thresholdPanel(experiment, gridPoint, levels, curves, rows, panels) {
  const threshold = experiment.threshold;
  // Above the plot: the grid point, a line per threshold, the legend.
  const lines = Math.max(rows.length, 1);
  const width = panelWidth(480, 900, panels), left = 56, right = 16, top = 58 + 16 * lines, bottom = 44;
  const plotHeight = Math.round(Math.min(360, Math.max(260, 0.45 * width)));
  const height = top + plotHeight + bottom, plotWidth = width - left - right;
  const x = stimulusScale(threshold, left, plotWidth);
  const yLow = -0.03, yHigh = 1.03;
  const sy = p => top + (1 - (p - yLow) / (yHigh - yLow)) * plotHeight;
  const sample = levels[0] || rows[0];
  const where = sample ? gridAxes(experiment).map(a => a + " = " + general(sample[a])).join(", ") : "";
  const interval = general(100 * threshold.credibility) + "%";
  let svg = svgOpen("threshold", width, height, ' data-grid-point="' + gridPoint + '"');
  const heading = where || (gridAxes(experiment).length === 0 ? "the " + threshold.stimulus + " at P(skid) = " +
                                general(threshold.target) : "grid point " + gridPoint);
  svg += '<text x="' + left + '" y="16" font-weight="600">' + escapeHtml(heading) + '</text>';
  if (rows.length === 0) svg += '<text x="' + left + '" y="34">no threshold estimated yet</text>';
  rows.forEach((r, i) => {
    svg += '<text x="' + left + '" y="' + (34 + 16 * i) + '">' +
           escapeHtml((r.edge === "single" ? "threshold" : r.edge + " edge") + ": " + thresholdEstimate(r, threshold) +
                      " [" + precise(r.interval_low) + ", " + precise(r.interval_high) + "], " + r.trials + " trials, " +
                      r.rounds + " rounds, " + r.status) + '</text>';
  });
  const ly = 34 + 16 * lines + 4;
  svg += '<circle cx="' + (left + 5) + '" cy="' + (ly - 4) + '" r="4" fill="#1f77b4"/><text x="' + (left + 14) + '" y="' + ly +
         '">trials per level (Wilson 95%)</text>';
  // Each key after the previous one's measured text.
  const curveX = left + 14 + textWidth("trials per level (Wilson 95%)") + 18;
  const curveText = "fitted curve (" + threshold.link + ")";
  svg += '<line x1="' + curveX + '" x2="' + (curveX + 14) + '" y1="' + (ly - 4) + '" y2="' + (ly - 4) +
         '" stroke="#d62728" stroke-width="2"/><text x="' + (curveX + 18) + '" y="' + ly + '">' +
         escapeHtml(curveText) + '</text>';
  const diamondX = curveX + 18 + textWidth(curveText) + 23;
  svg += '<polygon points="' + diamondX + ',' + (ly - 9) + ' ' + (diamondX + 5) + ',' + (ly - 4) + ' ' + diamondX + ',' +
         (ly + 1) + ' ' + (diamondX - 5) + ',' + (ly - 4) + '" fill="#000"/><text x="' + (diamondX + 11) + '" y="' + ly +
         '">threshold, ' + interval + ' credible interval</text>';
  svg += '<rect x="' + left + '" y="' + top + '" width="' + plotWidth + '" height="' + plotHeight +
         '" fill="#fff" stroke="#999"/>';
  for (const t of [0, 0.25, 0.5, 0.75, 1]) {
    svg += '<line x1="' + left + '" x2="' + (left + plotWidth) + '" y1="' + sy(t) + '" y2="' + sy(t) + '" stroke="#eee"/>';
    svg += '<text x="' + (left - 6) + '" y="' + (sy(t) + 4) + '" text-anchor="end">' + general(t) + '</text>';
  }
  for (const t of x.ticks) {
    const px = x.position(t);
    svg += '<line x1="' + px + '" x2="' + px + '" y1="' + (top + plotHeight) + '" y2="' + (top + plotHeight + 4) + '" stroke="#666"/>';
    svg += '<text x="' + px + '" y="' + (top + plotHeight + 17) + '" text-anchor="middle">' + general(t) + '</text>';
  }
  svg += '<text x="' + (left + plotWidth / 2) + '" y="' + (height - 8) + '" text-anchor="middle">' +
         escapeHtml(threshold.stimulus + (threshold.scale === "log" ? " (log scale)" : "")) + '</text>';
  svg += '<text transform="translate(14,' + (top + plotHeight / 2) + ') rotate(-90)" text-anchor="middle">P(skid)</text>';
  svg += '<line class="target" x1="' + left + '" x2="' + (left + plotWidth) + '" y1="' + sy(threshold.target) +
         '" y2="' + sy(threshold.target) + '" stroke="#666" stroke-dasharray="5,4"/>';
  for (const c of curves)
    svg += '<polyline class="curve" data-edge="' + escapeHtml(c.edge) + '" data-samples="' + c.samples.length +
           '" fill="none" stroke="#d62728" stroke-width="2" points="' +
           c.samples.map(([s, p]) => x.position(s).toFixed(2) + "," + sy(p).toFixed(2)).join(" ") + '"/>';
  const most = Math.max(1, ...levels.map(l => l.trials));
  const stimulusOf = l => l[threshold.stimulus];
  for (const l of levels) {
    const px = x.position(stimulusOf(l)), p = l.skid_pct / 100;
    svg += '<line x1="' + px + '" x2="' + px + '" y1="' + sy(l.skid_ci_high / 100) + '" y2="' + sy(l.skid_ci_low / 100) +
           '" stroke="#1f77b4" stroke-width="1.2"/>';
    const r = 2.5 + 4.5 * Math.sqrt(l.trials / most);  // area by trials
    svg += '<circle class="level" cx="' + px + '" cy="' + sy(p) + '" r="' + r.toFixed(2) + '" fill="#1f77b4" fill-opacity="0.8"' +
           ' data-grid-point="' + gridPoint + '" data-level="' + l.level + '" data-point="' + l.point +
           '" data-stimulus="' + stimulusOf(l) + '" data-trials="' + l.trials + '" data-skids="' + l.skids +
           '" data-skid-pct="' + l.skid_pct + '" data-skid-ci-low="' + l.skid_ci_low + '" data-skid-ci-high="' +
           l.skid_ci_high + '"><title>' + escapeHtml(threshold.stimulus + " = " + general(stimulusOf(l)) + ": " +
           l.skids + " of " + l.trials + " skid") + '</title></circle>';
  }
  // The counts themselves where there is room for them: a label at most every 34 px, the
  // level with more trials first (hover shows every level's).
  const labelled = [];
  for (const l of [...levels].sort((a, b) => b.trials - a.trials)) {
    const px = x.position(stimulusOf(l));
    if (labelled.some(q => Math.abs(q - px) < 34)) continue;
    labelled.push(px);
    const labelX = Math.min(Math.max(px, left + 14), left + plotWidth - 14);  // inside the frame
    svg += '<text class="count" x="' + labelX + '" y="' + (sy(l.skid_ci_high / 100) - 5) +
           '" text-anchor="middle" fill="#555" font-size="10" stroke="#fafafa" stroke-width="3" paint-order="stroke">' +
           l.skids + '/' + l.trials + '</text>';
  }
  for (const r of rows) {
    const y = sy(threshold.target), low = x.position(r.interval_low), high = x.position(r.interval_high);
    const px = x.position(r.estimate);
    svg += '<line x1="' + low + '" x2="' + high + '" y1="' + y + '" y2="' + y + '" stroke="#000" stroke-width="2"/>';
    for (const end of [low, high])
      svg += '<line x1="' + end + '" x2="' + end + '" y1="' + (y - 6) + '" y2="' + (y + 6) + '" stroke="#000" stroke-width="2"/>';
    // Open when the estimate is pinned at an end of its range (the threshold lies beyond it).
    const pinned = r.range === "below" || r.range === "above";
    svg += '<polygon class="threshold" points="' + px + ',' + (y - 7) + ' ' + (px + 7) + ',' + y + ' ' + px + ',' +
           (y + 7) + ' ' + (px - 7) + ',' + y + '" fill="' + (pinned ? "#fff" : "#000") + '" stroke="#000" stroke-width="1.5"' +
           ' data-grid-point="' + r.grid_point + '" data-edge="' + escapeHtml(r.edge) + '" data-estimate="' + r.estimate +
           '" data-interval-low="' + r.interval_low + '" data-interval-high="' + r.interval_high + '" data-status="' +
           escapeHtml(r.status) + '" data-trials="' + r.trials + '" data-rounds="' + r.rounds + '"' + (r.range !== undefined ? ' data-range="' + escapeHtml(r.range) + '"' : "") +
           '><title>' + escapeHtml(r.edge + " threshold " + thresholdEstimate(r, threshold) + ", " + interval +
           " credible interval [" + precise(r.interval_low) + ", " + precise(r.interval_high) + "]") + '</title></polygon>';
  }
  return svg + '</svg>';
}

function thresholdFigures(answer) {
  const byGridPoint = new Map();
  const panel = g => {
    if (!byGridPoint.has(g)) byGridPoint.set(g, {levels: [], curves: [], rows: []});
    return byGridPoint.get(g);
  };
  for (const l of answer.levels) panel(l.grid_point).levels.push(l);
  for (const c of answer.curves) panel(c.grid_point).curves.push(c);
  for (const r of answer.thresholds) panel(r.grid_point).rows.push(r);
  if (byGridPoint.size === 0) return '<p class="note">no trials stored yet</p>';
  return [...byGridPoint.keys()].sort((a, b) => a - b)
      .map(g => thresholdPanel(answer.experiment, g, byGridPoint.get(g).levels, byGridPoint.get(g).curves,
                               byGridPoint.get(g).rows, byGridPoint.size)).join("");
}

function thresholdTable(answer) {
  const experiment = answer.experiment, threshold = experiment.threshold;
  const axes = gridAxes(experiment);
  const interval = general(100 * threshold.credibility) + "% interval";
  let html = '<table id="threshold-table"><tr><th>grid point</th>' + axes.map(a => '<th>' + escapeHtml(a) + '</th>').join("") +
             '<th class="text">edge</th><th>' + escapeHtml(threshold.stimulus) + '</th><th>' + interval +
             '</th><th>trials</th><th>skids</th><th>rounds</th><th class="text">status</th></tr>';
  for (const r of answer.thresholds)
    html += '<tr class="threshold-row"><td>' + r.grid_point + '</td>' +
            axes.map(a => '<td>' + escapeHtml(general(r[a])) + '</td>').join("") +
            '<td class="text">' + escapeHtml(r.edge) + '</td><td>' + escapeHtml(thresholdEstimate(r, threshold)) +
            '</td><td>[' + precise(r.interval_low) + ', ' + precise(r.interval_high) + ']</td><td>' + r.trials +
            '</td><td>' + r.skids + '</td><td>' + r.rounds + '</td><td class="text status-' + escapeHtml(r.status) + '">' +
            escapeHtml(r.status) + '</td></tr>';
  html += '</table><p class="note">the ' + escapeHtml(threshold.stimulus) + ' at which ' +
          general(100 * threshold.target) + '% of trials skid; estimate: the posterior median, interval: ' +
          'equal-tailed credible interval (docs/ADAPTIVE.md)</p>';
  return html;
}

// Its own view, /thresholds (ReportKind's kDashboardView). Adaptive: its progress is its rounds
// and thresholds converged (the "adaptive" keys of `status`), never a share of its budget; its
// state is its rounds, thresholds converged and budget spent from its rows.
KIND_VIEWS.threshold = {
  endpoint: "thresholds", figure: thresholdFigures, table: thresholdTable,
  progress: a => a.thresholds === undefined ? "" :
      "round " + a.rounds + (a.rounds_limit ? " of at most " + a.rounds_limit : "") + ": " + a.converged + "/" +
      a.thresholds + " converged" + (a.budget_spent > 0 ? ", " + a.budget_spent + " budget spent" : ""),
  state: (e, answer) => {
    const parts = [];
    const rows = answer.thresholds;
    const count = status => rows.filter(r => r.status === status).length;
    const rounds = rows.reduce((n, r) => Math.max(n, r.rounds), 0);
    parts.push("round " + rounds, count("converged") + "/" + rows.length + " thresholds converged");
    if (count("budget_spent") > 0) parts.push(count("budget_spent") + " budget spent");
    parts.push(e.results_done + " " + e.results + " done (budget " + e.results_total + ")");
    return parts;
  },
};
