// ---- trials experiments: their figures and table -----------------------------------------
// (kinds/trials/report/trials_view.js, spliced into dashboard/src/dashboard_page.html by
// dashboard/CMakeLists.txt)

// A measure's name on an axis, as `bikeofc plot` writes it.
const MEASURE_LABELS = {rms_cog_lean_mean: "RMS CoG lean [rad]", skid_pct: "skid [%]"};

function trialFigures(experiment, points) {
  const axes = experiment.axes;
  const xName = axes.length > 0 ? axes[0] : "point";
  const others = axes.slice(1);
  const measured = points.filter(p => p.trials > 0);
  if (measured.length === 0) return '<p class="note">no trials stored yet</p>';
  const xAxis = axisPositions(points.map(p => axes.length > 0 ? p[xName] : p.point));
  const groups = new Map();
  for (const p of measured) {
    const key = seriesKey(p, others);
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(p);
  }
  const xOf = p => xAxis.position(axes.length > 0 ? p[xName] : p.point);
  const xDomain = points.map(xOf);
  const where = p => axes.map(a => a + " = " + general(p[a])).join(", ") + " (point " + p.point + ")";
  const attributes = p => 'data-point="' + p.point + '" data-trials="' + p.trials + '"';
  const labels = [...groups.keys()];
  const skid = labels.map((label, index) => ({label, index, points: groups.get(label).map(p => ({
      x: xOf(p), y: p.skid_pct, low: p.skid_ci_low, high: p.skid_ci_high,
      attributes: attributes(p) + ' data-skid-pct="' + p.skid_pct + '" data-skid-ci-low="' +
                  p.skid_ci_low + '" data-skid-ci-high="' + p.skid_ci_high + '"',
      title: where(p) + ": skid " + fixed(p.skid_pct, 1) + "% [" + fixed(p.skid_ci_low, 1) + ", " +
             fixed(p.skid_ci_high, 1) + "] of " + p.trials + " trials"}))}));
  const lean = labels.map((label, index) => ({label, index, points: groups.get(label)
      .filter(p => p.rms_cog_lean_mean !== null)
      .map(p => ({x: xOf(p), y: p.rms_cog_lean_mean, low: null, high: null,
                  attributes: attributes(p) + ' data-rms-cog-lean-mean="' + p.rms_cog_lean_mean + '"',
                  title: where(p) + ": RMS CoG lean " + meanSd(p.rms_cog_lean_mean, p.rms_cog_lean_sd) +
                         " rad over " + p.steady_trials + " trials without skid"}))}))
      .filter(s => s.points.length > 0);
  const hidden = hiddenSeries.get(experiment.id) || new Set();
  const width = panelWidth(420, 900, lean.length > 0 ? 2 : 1);
  const height = Math.round(Math.min(440, Math.max(280, 0.62 * width)));
  let html = linePanel({name: "skid", title: "A  skid % (Wilson 95% interval)", series: skid, xAxis, xDomain,
                        xLabel: xName, yLabel: MEASURE_LABELS.skid_pct, yMin: 0, yMax: 100, width, height, hidden});
  if (lean.length > 0)
    html += linePanel({name: "lean", title: "B  RMS CoG lean, trials without skid", series: lean, xAxis, xDomain,
                       xLabel: xName, yLabel: MEASURE_LABELS.rms_cog_lean_mean, yMin: 0, width, height, hidden});
  if (labels.length > 1 || labels[0])
    html += legendSvg(skid.map(s => ({label: s.label, index: s.index, colour: seriesColour(s.index),
                                      shape: seriesShape(s.index)})), figureWidth(), hidden, "marker");
  return html;
}

function trialTable(experiment, points) {
  const axes = experiment.axes;
  let html = pointHeader(axes) +
             '<th>trials</th><th>skid %</th><th>95% CI</th><th>rms_cog_lean [rad]</th><th>max_curvature [1/m]</th></tr>';
  for (const p of points)
    html += '<tr>' + pointCells(axes, p) +
            '<td>' + p.trials + '</td><td>' + fixed(p.skid_pct, 1) + '</td><td>' +
            (p.skid_ci_low === null ? "-" : "[" + fixed(p.skid_ci_low, 1) + ", " + fixed(p.skid_ci_high, 1) + "]") +
            '</td><td>' + meanSd(p.rms_cog_lean_mean, p.rms_cog_lean_sd) +
            '</td><td>' + meanSd(p.max_curvature_mean, p.max_curvature_sd) + '</td></tr>';
  return html + '</table>';
}

// The per-point rows of /points (ReportKind's dashboard_points).
KIND_VIEWS.trials = {endpoint: "points", figure: a => trialFigures(a.experiment, a.points),
                     table: a => trialTable(a.experiment, a.points)};
