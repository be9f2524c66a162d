// ---- stability experiments: the stability map and table ----------------------------------
// (kinds/stability/report/stability_view.js, spliced into dashboard/src/dashboard_page.html by
// dashboard/CMakeLists.txt)

// Diverging colours around the stability boundary: blue stable, red unstable, white on it.
function divergingColour(t) {  // t in [-1, 1]
  const clamp = Math.max(-1, Math.min(1, t));
  const a = Math.abs(clamp);
  const [r, g, b] = clamp < 0 ? [255 - a * 222, 255 - a * 153, 255 - a * 75]
                              : [255 - a * 42, 255 - a * 216, 255 - a * 223];
  return "rgb(" + Math.round(r) + "," + Math.round(g) + "," + Math.round(b) + ")";
}

function stabilityFigure(experiment, points) {
  const axes = experiment.axes;
  const analysed = points.filter(p => p.analysed);
  if (analysed.length === 0) return '<p class="note">no point analysed yet</p>';
  // The rightmost root: the continuous loop's spectral abscissa where there is one (the PD
  // rider), else the sampled loop's spectral radius; the boundary is 0, or 1.
  const continuous = analysed.some(p => p.spectral_abscissa !== null);
  const field = continuous ? "spectral_abscissa" : "spectral_radius";
  const boundary = continuous ? 0 : 1;
  const xName = axes[0], yName = axes.length > 1 ? axes[1] : null;
  const fixedAxes = axes.slice(2);
  const first = points[0];
  const shown = points.filter(p => fixedAxes.every(a => JSON.stringify(p[a]) === JSON.stringify(first[a])));
  const xAxis = axisPositions(shown.map(p => p[xName]));
  const yAxis = yName ? axisPositions(shown.map(p => p[yName])) : null;
  const xs = [...new Set(shown.map(p => xAxis.position(p[xName])))].sort((a, b) => a - b);
  const ys = yName ? [...new Set(shown.map(p => yAxis.position(p[yName])))].sort((a, b) => a - b) : [0];
  const values = analysed.map(p => p[field]).filter(v => v !== null);
  // Each side of the boundary scaled to its own extreme, so that a faintly stable region
  // next to strongly unstable ones still shows blue; the bar states both ends.
  const above = Math.max(...values.map(v => v - boundary), 1e-12);
  const below = Math.max(...values.map(v => boundary - v), 1e-12);
  const shade = v => divergingColour(v >= boundary ? (v - boundary) / above : (v - boundary) / below);
  const width = panelWidth(420, 760), height = Math.round(0.78 * width), left = 70, right = 110, top = 30, bottom = 48;
  const plotWidth = width - left - right, plotHeight = height - top - bottom;
  const cellWidth = plotWidth / xs.length, cellHeight = plotHeight / ys.length;
  let svg = svgOpen("stability", width, height);
  svg += '<text x="' + left + '" y="18" font-weight="600">' + escapeHtml(field) + ' (stable: ' +
         (continuous ? "< 0" : "< 1") + ')' + (fixedAxes.length ? ", " + escapeHtml(fixedAxes.map(a => a + " = " +
         general(first[a])).join(", ")) : "") + '</text>';
  for (const p of shown) {
    const i = xs.indexOf(xAxis.position(p[xName]));
    const j = yName ? ys.indexOf(yAxis.position(p[yName])) : 0;
    const value = p.analysed ? p[field] : null;
    const colour = value === null ? "#e0e0e0" : shade(value);
    svg += '<rect class="cell" x="' + (left + i * cellWidth) + '" y="' + (top + (ys.length - 1 - j) * cellHeight) +
           '" width="' + (cellWidth + 0.5) + '" height="' + (cellHeight + 0.5) + '" fill="' + colour +
           '" data-point="' + p.point + '" data-' + field.replace(/_/g, "-") + '="' + value + '"/>';
  }
  svg += '<rect x="' + left + '" y="' + top + '" width="' + plotWidth + '" height="' + plotHeight +
         '" fill="none" stroke="#999"/>';
  const label = (axis, position) => axis.numeric ? general(position) : JSON.parse(axis.categories[position]);
  const every = n => Math.max(1, Math.ceil(n / 8));
  xs.forEach((x, i) => {
    if (i % every(xs.length)) return;
    svg += '<text x="' + (left + (i + 0.5) * cellWidth) + '" y="' + (top + plotHeight + 17) +
           '" text-anchor="middle">' + escapeHtml(label(xAxis, x)) + '</text>';
  });
  if (yName) ys.forEach((y, j) => {
    if (j % every(ys.length)) return;
    svg += '<text x="' + (left - 6) + '" y="' + (top + (ys.length - 0.5 - j) * cellHeight + 4) +
           '" text-anchor="end">' + escapeHtml(label(yAxis, y)) + '</text>';
  });
  svg += '<text x="' + (left + plotWidth / 2) + '" y="' + (height - 8) + '" text-anchor="middle">' + escapeHtml(xName) + '</text>';
  if (yName) svg += '<text transform="translate(14,' + (top + plotHeight / 2) + ') rotate(-90)" text-anchor="middle">' + escapeHtml(yName) + '</text>';
  // Colour bar with its stated range: the largest value, the boundary, the smallest.
  const barX = left + plotWidth + 30, steps = 40;
  for (let k = 0; k < steps; ++k) {
    const t = 1 - 2 * (k + 0.5) / steps;
    svg += '<rect x="' + barX + '" y="' + (top + k * plotHeight / steps) + '" width="16" height="' +
           (plotHeight / steps + 0.5) + '" fill="' + divergingColour(t) + '"/>';
  }
  for (const [t, text] of [[1, boundary + above], [0, boundary], [-1, boundary - below]])
    svg += '<text x="' + (barX + 20) + '" y="' + (top + (1 - t) / 2 * plotHeight + 4) + '">' + general(text) + '</text>';
  return svg + '</svg>';
}

function stabilityTable(experiment, points) {
  const axes = experiment.axes;
  let html = pointHeader(axes) +
             '<th>spectral_radius</th><th>stable</th><th>spectral_abscissa [1/s]</th><th>continuous_stable</th></tr>';
  for (const p of points)
    html += '<tr>' + pointCells(axes, p) +
            '<td>' + fixed(p.spectral_radius, 6) + '</td><td>' + (p.analysed ? p.stable : "-") + '</td><td>' +
            fixed(p.spectral_abscissa, 4) + '</td><td>' + (p.continuous_stable === null ? "-" : p.continuous_stable) + '</td></tr>';
  return html + '</table>';
}

// The analyses of /points (ReportKind's dashboard_points).
KIND_VIEWS.stability = {endpoint: "points", figure: a => stabilityFigure(a.experiment, a.points),
                        table: a => stabilityTable(a.experiment, a.points)};
