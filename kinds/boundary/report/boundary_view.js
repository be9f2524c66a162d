// ---- boundary experiments: their traced boundaries ---------------------------------------
// (kinds/boundary/report/boundary_view.js, spliced into dashboard/src/dashboard_page.html by
// dashboard/CMakeLists.txt)

// The plane with every boundary's polylines, one colour per grid point; with a single
// boundary also the analysed points, stable or unstable (as `bikeofc plot` draws them).
// An axis's label: the parameter's name and its unit as the parameter registry gives it.
function withUnit(name, unit) { return unit ? name + " [" + unit + "]" : name; }

function planeGridAxes(experiment) {
  return experiment.axes.filter(a => a !== experiment.boundary.x && a !== experiment.boundary.y);
}

function boundaryFigure(answer) {
  const plane = answer.experiment.boundary, rows = answer.boundaries;
  if (rows.length === 0) return '<p class="note">no level stored yet</p>';
  const width = panelWidth(420, 760), height = Math.round(0.8 * width), left = 62, right = 20, top = 30, bottom = 48;
  const plotWidth = width - left - right, plotHeight = height - top - bottom;
  const [xLow, xHigh] = plane.x_range, [yLow, yHigh] = plane.y_range;
  const sx = x => left + (x - xLow) / (xHigh - xLow) * plotWidth;
  const sy = y => top + (1 - (y - yLow) / (yHigh - yLow)) * plotHeight;
  const axes = planeGridAxes(answer.experiment);
  const name = r => axes.length ? axes.map(a => a + " = " + general(r[a])).join(", ") : "boundary";
  let svg = svgOpen("boundary", width, height);
  svg += '<text x="' + left + '" y="18" font-weight="600">stable-region boundary in ' +
         escapeHtml(plane.x + " x " + plane.y) + '</text>';
  svg += '<rect x="' + left + '" y="' + top + '" width="' + plotWidth + '" height="' + plotHeight +
         '" fill="none" stroke="#999"/>';
  if (rows.length === 1)
    for (const p of answer.samples)
      svg += '<circle class="sample" cx="' + sx(p.x) + '" cy="' + sy(p.y) + '" r="1.6" fill="' +
             (p.stable ? "#2166ac" : "#d6604d") + '" data-stable="' + p.stable + '"/>';
  rows.forEach((r, k) => {
    const colour = rows.length === 1 ? "#000" : COLOURS[k % COLOURS.length];
    r.polylines.forEach((line, l) => {
      svg += '<polyline class="boundary" fill="none" stroke="' + colour + '" stroke-width="2" data-grid-point="' +
             r.grid_point + '" data-line="' + l + '" data-vertices="' + line.length + '" points="' +
             line.map(([x, y]) => sx(x) + ',' + sy(y)).join(" ") + '"/>';
    });
  });
  for (const t of niceTicks(xLow, xHigh, 6))
    if (t >= xLow && t <= xHigh)
      svg += '<text x="' + sx(t) + '" y="' + (top + plotHeight + 17) + '" text-anchor="middle">' + general(t) + '</text>';
  for (const t of niceTicks(yLow, yHigh, 6))
    if (t >= yLow && t <= yHigh)
      svg += '<text x="' + (left - 6) + '" y="' + (sy(t) + 4) + '" text-anchor="end">' + general(t) + '</text>';
  svg += '<text class="x-label" x="' + (left + plotWidth / 2) + '" y="' + (top + plotHeight + 36) + '" text-anchor="middle">' +
         escapeHtml(withUnit(plane.x, plane.x_unit)) + '</text>';
  svg += '<text class="y-label" transform="translate(14,' + (top + plotHeight / 2) + ') rotate(-90)" text-anchor="middle">' +
         escapeHtml(withUnit(plane.y, plane.y_unit)) + '</text>';
  svg += '</svg>';
  // Every grid point's boundary named in full under the plane (no toggle: each is a region).
  if (rows.length > 1 || axes.length > 0)
    svg += legendSvg(rows.map((r, k) => ({label: name(r) + (r.status === "done" ? "" : " (tracing)"), index: k,
                                          colour: rows.length === 1 ? "#000" : COLOURS[k % COLOURS.length]})),
                     width, null, "line");
  return svg;
}

function boundaryTable(answer) {
  const axes = planeGridAxes(answer.experiment);
  let html = '<table id="boundary-table"><tr><th>grid point</th>' + axes.map(a => '<th>' + escapeHtml(a) + '</th>').join("") +
             '<th class="text">status</th><th>level</th><th>evaluations</th><th>lattice</th><th>stable share</th>' +
             '<th>polylines</th><th>vertices</th></tr>';
  for (const r of answer.boundaries)
    html += '<tr class="boundary-row"><td>' + r.grid_point + '</td>' +
            axes.map(a => '<td>' + escapeHtml(general(r[a])) + '</td>').join("") +
            '<td class="text status-' + escapeHtml(r.status) + '">' + escapeHtml(r.status) + '</td><td>' + r.level +
            '</td><td>' + r.evaluations + '</td><td>' + r.lattice_points + ' x ' + r.lattice_points + '</td><td>' +
            fixed(r.stable_fraction, 4) + '</td><td>' + r.polylines.length + '</td><td>' +
            r.polylines.reduce((n, line) => n + line.length, 0) + '</td></tr>';
  return html + '</table><p class="note">level: the trace\'s level being analysed (0 the coarse grid); ' +
         'stable share: of the lattice the trace stands for (docs/ADAPTIVE.md)</p>';
}

// Its own view, /boundaries (ReportKind's kDashboardView). Adaptive: its progress is its level
// and boundaries traced (the "adaptive" keys of `status`); its state the level of the spec's
// levels and the boundaries traced, from its rows.
KIND_VIEWS.boundary = {
  endpoint: "boundaries", figure: boundaryFigure, table: boundaryTable,
  progress: a => a.boundaries === undefined ? "" :
      "level " + a.level + "/" + a.levels + ": " + a.traced + "/" + a.boundaries + " traced",
  state: (e, answer, about) => {
    const rows = answer.boundaries;
    // A trace's level is levels + 1 once it is done (`results`): all of them traced.
    const levels = about && about.spec.boundary && about.spec.boundary.levels;
    const level = Math.min(rows.reduce((n, r) => Math.max(n, r.level), 0), levels === undefined ? Infinity : levels);
    return ["level " + level + (levels !== undefined ? " of " + levels : ""),
            rows.filter(r => r.status === "done").length + "/" + rows.length + " boundaries traced",
            e.results_done + " " + e.results + " done (budget " + e.results_total + ")"];
  },
};
