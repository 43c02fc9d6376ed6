// Which runs the page allows in the sea chosen (www/sea-needs.js): its buttons' commands are
// in the core's table (`commandSeas()`), a button is stopped exactly where the core refuses
// its command (checked by calling the core in Node), and the reason says what to do.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let hw, N, M, table;
before(async () => {
  hw = await loadCore();
  N = await pageModule('sea-needs.js');
  M = await pageModule('messages.js');
  table = hw.commandSeas();
});

/** The form's sea choices as scenarios (small, no radiation or diffraction). */
const SEAS = {
  still: { hydrodynamics: 'none', wave: null },
  wave: { hydrodynamics: 'none', wave: {} },
  irregular: { hydrodynamics: 'none', sea_state: { component_count: 8, hs_m: 2 } },
};

/** The core call of each command as the page's workers make it (worker.js). */
const CALL = {
  sweep: (s) => hw.sweepPositions(s, [0.5], false),
  'gm-wave': (s) => hw.gmWave(s, { from: 0, to: 1, step: 0.5 }),
  mathieu: (s) => hw.mathieu(s),
  spectrum: (s) => hw.spectrum(s),
  probability: (s) => hw.probability(s, { onsets: 1, seeds: 1, record_s: 10 }),
  'roll-stats': (s) => hw.rollStats(s, { seeds: 1, record_s: 10 }),
};

test('every run button\'s command is in the core\'s table, and the table covers every sea', () => {
  const names = new Set(table.map((c) => c.command));
  for (const [id, command] of Object.entries(N.BUTTON_COMMAND)) assert.ok(names.has(command), `${id}: ${command}`);
  for (const c of table) assert.deepEqual(Object.keys(c).sort(), ['command', 'regular_wave', 'sea_state', 'still_water']);
  assert.equal(table.find((c) => c.command === 'sweep').sea_state, false);
});

test('a button is stopped exactly where the core refuses its command, with a reason in the page\'s words', () => {
  const commands = [...new Set(Object.values(N.BUTTON_COMMAND))];
  let stopped = 0;
  for (const command of commands) {
    for (const [choice, scenario] of Object.entries(SEAS)) {
      const why = N.seaNeed(command, choice, table);
      if (!why) continue; // allowed: the runs themselves are the other tests' (and cost seconds)
      stopped++;
      assert.throws(() => CALL[command](structuredClone(scenario)), (e) => /field `(sea_state|wave)`/.test(e.message), `${command} in ${choice}`);
      if (choice === 'irregular') assert.match(why, /needs a regular wave.*“Probability \(sea state\)” tab, or choose a regular wave under Sea\.$/, why);
      else if (command === 'probability' || command === 'roll-stats') assert.match(why, /needs a sea state: choose “sea state \(irregular\)” under Sea\.$/);
      else assert.match(why, /needs a wave: choose a regular wave under Sea\.$/);
    }
  }
  // sweep, GM in waves and Mathieu in a sea state; GM and Mathieu in still water; the
  // probability and the roll statistics in still water and a regular wave.
  assert.equal(stopped, 3 + 2 + 4);
  assert.equal(N.seaNeed('spectrum', 'irregular', table), null, 'the roll spectrum runs in a sea state');
  assert.equal(N.seaNeed('sweep', 'still', table), null);
  assert.match(N.seaNeed('sweep', 'irregular', table), /^The crest sweep needs a regular wave or still water: in a sea state the crest at the onset is a matter of chance\./);
  assert.match(N.seaNeed('mathieu', 'irregular', table), /^The Mathieu chart needs a regular wave:/);
  assert.equal(N.seaNeed('sweep', 'irregular', table, { short: true }), 'The crest sweep needs a regular wave or still water, not a sea state.');
  // A command the table does not know is left to the core.
  assert.equal(N.seaNeed('no-such', 'irregular', table), null);
});

test('the core\'s refusals (the backstop) in the page\'s words', () => {
  for (const [command, name, only] of [['sweep', 'The crest sweep', false], ['gm-wave', 'GM in the wave', true], ['mathieu', 'The Mathieu chart', true]]) {
    let message = '';
    try { CALL[command](structuredClone(SEAS.irregular)); } catch (e) { message = e.message; }
    const x = M.explain(message);
    assert.ok(x.text.startsWith(`${name} needs a regular wave${only ? ':' : ' or still water:'}`), `${command}: ${x.text} (${message})`);
  }
});
