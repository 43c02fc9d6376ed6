// heelwave page: loads the WebAssembly core and shows the default scenario's hydrostatics,
// heeling lever and GZ curve. All computation is client-side.
import init, * as hw from './pkg/heelwave.js';

const status = document.getElementById('status');

function row(tbody, label, value, unit, digits = 3) {
  const tr = document.createElement('tr');
  const a = document.createElement('td'); a.textContent = label;
  const b = document.createElement('td'); b.className = 'num';
  b.textContent = value === null || value === undefined ? '—' : Number(value).toFixed(digits);
  const c = document.createElement('td'); c.textContent = unit;
  tr.append(a, b, c); tbody.append(tr);
}

async function main() {
  await init();
  const scenario = {};
  const h = hw.hydrostatics(scenario);
  document.getElementById('hull-name').textContent = `${h.hull}, ${h.panels} panels`;
  const t = document.querySelector('#hydro-table tbody');
  row(t, 'Draft at midships', h.draft_m, 'm');
  row(t, 'Trim (bow up +)', h.trim_deg, '°');
  row(t, 'Displaced volume', h.volume_m3, 'm³', 1);
  row(t, 'LCB from AP', h.lcb_m, 'm');
  row(t, 'KB', h.kb_m, 'm');
  row(t, 'BMt', h.bmt_m, 'm');
  row(t, 'KMt', h.kmt_m, 'm');
  row(t, 'GMt', h.gmt_m, 'm');
  row(t, 'Waterplane area', h.waterplane_area_m2, 'm²', 1);
  row(t, 'LCF from AP', h.lcf_m, 'm');
  row(t, 'Wetted area', h.wetted_area_m2, 'm²', 1);
  row(t, 'CB / CP / CM', null, `${h.cb.toFixed(3)} / ${h.cp.toFixed(3)} / ${h.cm.toFixed(3)}`);
  const he = hw.heeling(scenario);
  const gz = hw.gz(scenario, { heel_max_deg: 90, heel_step_deg: 1 });
  const u = document.querySelector('#heeling-table tbody');
  row(u, 'Heeling lever (30° dynamic angle)', he.lever_m, 'm');
  row(u, 'Heeling moment Δ·g·l', he.moment_kn_m / 1000, 'MN·m', 2);
  row(u, 'Static angle (GZ = l)', he.static_angle_deg, '°', 2);
  row(u, 'Dynamic angle (energy balance)', he.dynamic_angle_deg, '°', 2);
  row(u, 'Deck-edge immersion', gz.deck_edge_immersion_deg, '°', 1);
  row(u, 'Vanishing angle', gz.vanishing_angle_deg, '°', 1);
  hw.drawGz('gz-chart', gz, he);
  status.textContent = `Ready — heelwave ${hw.version()}`;
}

main().catch((e) => {
  status.classList.add('error');
  status.textContent = `Error: ${e && e.message ? e.message : e}`;
});
