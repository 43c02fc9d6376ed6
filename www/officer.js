// The officer's parts of the page: the ship-and-loading fields the stability rules need
// (hull from dimensions, free-surface moment, windage, downflooding angle, bilge keels,
// service speed, passenger ship), the heeling cause with only its own fields, the criteria
// card (the core's `criteria`: every row, the overall verdict); the weather criterion's GZ
// chart is drawn by officer-ui.js from the core's `criteriaChart`. Every field is made from the core's schema
// (unit, range, default, description); this module only names them in words.
// The pure functions (fieldId, verdictOf, rollBanner, causeFields) are
// unit-tested in Node (tests/js/officer.test.mjs); the rest writes to the page through
// textContent only.

/** The form's input id of a scenario field of this module: `criteria.windage_area_m2` → `criteria-windage-area-m2`. */
export function fieldId(path) {
  return path.replace(/[._]/g, '-');
}

/** Labels in the form's words (the unit, range and default come from the schema). */
export const LABELS = {
  'hull_spec.form': 'Form',
  'hull_spec.lpp_m': 'Length Lpp',
  'hull_spec.beam_m': 'Beam B',
  'hull_spec.draft_m': 'Design draught T',
  'hull_spec.depth_m': 'Depth D',
  'hull_spec.block_coefficient': 'Block coefficient CB',
  'hull_spec.midship_coefficient': 'Midship coefficient CM',
  'hull_spec.parallel_middle_body': 'Parallel middle body',
  hull_lpp_m: 'Lpp of the mesh',
  hull_ap_x_m: 'AP at mesh x',
  'loading.free_surface_moment_t_m': 'Free-surface moment',
  'criteria.downflooding_angle_deg': 'Downflooding angle',
  'criteria.windage_area_m2': 'Windage area',
  'criteria.windage_height_m': 'Windage height',
  'criteria.bilge_keel_area_m2': 'Bilge-keel area',
  'criteria.service_speed_m_s': 'Service speed',
  'criteria.passenger_ship': 'passenger ship (IS Code 3.1 crowding heel)',
  'criteria.crowding_persons': 'Passengers crowding',
  'criteria.crowding_shift_m': 'Crowding shift',
  'heeling.cause.moment_kn_m': 'Heeling moment',
  'heeling.cause.weight_t': 'Weight',
  'heeling.cause.transverse_m': 'Moved across by',
  'heeling.cause.load_kg_m': 'Load KG before the lift',
  'heeling.cause.load_y_m': 'Load off centreline before',
  'heeling.cause.boom_head_height_m': 'Boom head height',
  'heeling.cause.outreach_m': 'Outreach of the boom head',
};

export const HINTS = {
  'hull_spec.parallel_middle_body': 'parametric form',
  hull_ap_x_m: 'mesh coordinates',
  'loading.free_surface_moment_t_m': 'slack tanks',
  'criteria.windage_height_m': 'centre above WL',
  'criteria.downflooding_angle_deg': 'blank: not known',
  'heeling.cause.transverse_m': '+ to starboard',
  'heeling.cause.outreach_m': '+ to starboard',
};

export const FORM_LABELS = {
  parametric: 'parametric (generalised Wigley)', dtmb5415: 'DTMB 5415 scaled (frigate)',
  box_barge: 'box barge scaled', cargo: 'full-bodied cargo form scaled',
};

/** The groups of fields this module adds to the form, by the container they go into. */
export const GROUPS = {
  'dims-fields': ['hull_spec.form', 'hull_spec.lpp_m', 'hull_spec.beam_m', 'hull_spec.draft_m', 'hull_spec.depth_m',
    'hull_spec.block_coefficient', 'hull_spec.midship_coefficient', 'hull_spec.parallel_middle_body'],
  'mesh-fields': ['hull_lpp_m', 'hull_ap_x_m'],
  'rules-fields': ['loading.free_surface_moment_t_m', 'criteria.downflooding_angle_deg', 'criteria.windage_area_m2',
    'criteria.windage_height_m', 'criteria.bilge_keel_area_m2', 'criteria.service_speed_m_s',
    'criteria.passenger_ship', 'criteria.crowding_persons', 'criteria.crowding_shift_m'],
  'cause-fields': ['heeling.cause.moment_kn_m', 'heeling.cause.weight_t', 'heeling.cause.transverse_m',
    'heeling.cause.load_kg_m', 'heeling.cause.load_y_m', 'heeling.cause.boom_head_height_m', 'heeling.cause.outreach_m'],
};

/** The page's choices of "Moment given by": the study mode, a lever, and the core's causes. */
export const CAUSE_OPTIONS = [
  ['angle', 'study mode: sized for a dynamic angle (re-sized with the loading)'],
  ['lever', 'heeling lever'],
  ['moment', 'heeling moment'],
  ['wind', 'wind: the weather criterion’s steady wind and gust'],
  ['weight_shift', 'a weight shifted across the ship'],
  ['crane_lift', 'a crane lifting over the side'],
  ['crowding', 'passengers crowding to one side'],
];

/** The cause fields each kind uses (docs/interface.md `heeling.cause.kind`). */
export function causeFields(kind) {
  return {
    moment: [],
    wind: [],
    weight_shift: ['heeling.cause.weight_t', 'heeling.cause.transverse_m'],
    crane_lift: ['heeling.cause.weight_t', 'heeling.cause.load_kg_m', 'heeling.cause.load_y_m',
      'heeling.cause.boom_head_height_m', 'heeling.cause.outreach_m'],
    crowding: [],
  }[kind] ?? [];
}

/** Whether "Moment given by" names a cause of the core (not the page's lever, moment or study mode). */
export function isCause(by) {
  return ['wind', 'weight_shift', 'crane_lift', 'crowding'].includes(by);
}

/**
 * The overall verdict of a `criteria` result: {pass, failed: [row…], text}. Rows sharing an
 * `alternative` are one verdict that passes when one of them does (the core's all_pass).
 */
export function verdictOf(c) {
  const rows = c?.rows ?? [];
  const groups = new Map();
  const failed = [];
  for (const r of rows) {
    if (r.alternative) {
      const g = groups.get(r.alternative) ?? [];
      g.push(r);
      groups.set(r.alternative, g);
    } else if (!r.pass) failed.push(r);
  }
  for (const g of groups.values()) if (!g.some((r) => r.pass)) failed.push(...g);
  const pass = !!c?.all_pass && failed.length === 0;
  const n = rows.length;
  // Said from the same rows the table shows: how many read "pass", how many are a way of a
  // criterion that another way meets ("no (the other way passes)"), how many fail.
  const passing = rows.filter((r) => r.pass).length;
  const other = n - passing - failed.length;
  const others = other ? `; ${other} row${other > 1 ? 's are ways' : ' is a way'} of a criterion that its other way meets` : '';
  const text = pass
    ? `Every criterion checked is met for this loading: ${passing} of ${n} rows pass${others}.`
    : `FAILS ${failed.length} of ${n} criteria rows: ${[...new Set(failed.map((r) => `${r.clause} ${r.quantity}`))].slice(0, 3).join('; ')}${failed.length > 3 ? '; …' : '.'}`;
  return { pass, failed, text, passing, other };
}

/**
 * The roll result's banner: {cls, text}. Never a green "no capsize" when a criterion fails:
 * the largest roll is placed against the angles that matter (the core's angle_limits.summary),
 * and the banner is green only when the rules pass and the roll reached none of those angles.
 */
export function rollBanner(sim, criteria, fmtDeg = (v) => v.toFixed(1)) {
  const lim = sim.angle_limits;
  // The core's sentence in the form's words (it names the scenario field for scripts).
  let summary = (lim?.summary ?? '').replace(/criteria\.downflooding_angle_deg/g, 'enter it under “For the stability rules”').trim();
  if (summary && !/[.!?]$/.test(summary)) summary += '.';
  summary = summary.charAt(0).toUpperCase() + summary.slice(1);
  if (sim.capsized) {
    return { cls: 'banner bad', text: `CAPSIZE: the roll passed the capsize angle ${fmtDeg(sim.capsize_angle_deg)}° at t = ${fmtDeg(sim.capsize_time_s)} s. ${summary}`.trim() };
  }
  const reached = lim?.reached ?? [];
  const verdict = criteria ? verdictOf(criteria) : null;
  const rulesFail = verdict && !verdict.pass;
  const cls = reached.length || rulesFail ? 'banner warn' : verdict ? 'banner good' : 'banner neutral';
  const head = /largest roll/i.test(summary) ? 'No capsize in this run.' : `No capsize in this run: largest roll ${fmtDeg(sim.max_roll_deg)}°.`;
  const tail = rulesFail ? ' The loading fails the stability criteria (see the card above).' : verdict ? '' : ' The criteria are still being checked.';
  return { cls, text: `${head} ${summary}${tail}`.replace(/\s+/g, ' ').trim() };
}
