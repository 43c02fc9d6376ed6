// Which of the page's runs the sea chosen allows (issue 16): the core says which seas each
// command runs in (`commandSeas()`, the table its own checks read); a button whose command
// would refuse the sea of the form is disabled, with the reason and what to do instead in a
// line next to it, and enabled again when the sea changes back. The core's refusal stays as
// the backstop. `seaNeed` is pure (tests/js/sea-needs.test.mjs); `updateSeaNeeds` writes to
// the page, only through textContent.

const $ = (id) => document.getElementById(id);

/** The core command each run button starts (names as `commandSeas()` spells them). */
export const BUTTON_COMMAND = {
  'run-sweep': 'sweep',
  'rerun-sweep': 'sweep',
  'run-gm': 'gm-wave',
  'run-spectrum': 'spectrum',
  'run-mathieu': 'mathieu',
  'run-prob': 'probability',
  'prob-rerun': 'probability',
  'run-rollstats': 'roll-stats',
};

/** Buttons that repeat another's run: disabled with it, its line says why. */
const REPEATS = new Set(['rerun-sweep', 'prob-rerun']);

/** The form's sea choice (radio `sea`) as the table's field. */
const SEA_OF_CHOICE = { still: 'still_water', wave: 'regular_wave', irregular: 'sea_state' };

/** Each command in the page's words, and why a sea state gives it nothing to stand on. */
const WORDS = {
  sweep: ['The crest sweep', 'in a sea state the crest at the onset is a matter of chance'],
  'gm-wave': ['GM in the wave', 'in a sea state there is no one wave crest to balance the ship on'],
  mathieu: ['The Mathieu chart', 'in a sea state GM does not vary at one encounter frequency'],
  spectrum: ['The roll spectrum', ''],
  probability: ['The probability of a dynamic angle', ''],
  'roll-stats': ['Roll statistics', ''],
};

/**
 * Why `command` cannot run in the sea `choice` ('still', 'wave' or 'irregular') by the core's
 * `table` (`commandSeas()`), in the page's words with what to do instead; null when it can
 * (or when the table does not know the command: the core then decides). `short`: the need
 * alone, for the form's run bar (kept in view, so kept to a line or two; its note has the
 * button to the Probability tab).
 */
export function seaNeed(command, choice, table, { short = false } = {}) {
  const c = (table ?? []).find((x) => x.command === command);
  const sea = SEA_OF_CHOICE[choice];
  if (!c || !sea || c[sea]) return null;
  const [name, why] = WORDS[command] ?? [`“${command}”`, ''];
  if (sea === 'sea_state') {
    const needs = c.still_water ? 'a regular wave or still water' : 'a regular wave';
    if (short) return `${name} needs ${needs}, not a sea state.`;
    return `${name} needs ${needs}${why ? `: ${why}` : ''}. For this sea use the “Probability (sea state)” tab, or choose a regular wave under Sea.`;
  }
  if (c.sea_state && !c.regular_wave && !c.still_water) {
    return `${name} needs a sea state: choose “sea state (irregular)” under Sea.`;
  }
  return `${name} needs a wave: choose a regular wave under Sea.`;
}

let table = null;

/** Keep the core's table (app.js, at start-up: `hw.commandSeas()`). */
export function setCommandSeas(t) {
  table = t;
}

/** Whether the sea chosen stops the button `id`. */
export function seaBlocked(id) {
  return !!$(id)?.dataset.seaNeed;
}

/** A button's disabled state: while its run runs (`data-busy`), or when the sea stops it. */
export function settle(button) {
  button.disabled = button.dataset.busy === '1' || !!button.dataset.seaNeed;
}

/** Mark a button busy (its run is on) or not, and settle it. */
export function setBusyButton(button, on) {
  if (on) button.dataset.busy = '1'; else delete button.dataset.busy;
  settle(button);
}

/** The line under a button's row that says why it is disabled (made on first use). */
function needLine(button) {
  const id = `${button.id}-need`;
  let p = $(id);
  if (!p) {
    p = document.createElement('p');
    p.id = id;
    p.className = 'need';
    p.hidden = true;
    const row = button.closest('.actions') ?? button;
    row.after(p);
    const was = button.getAttribute('aria-describedby');
    button.setAttribute('aria-describedby', was ? `${was} ${id}` : id);
  }
  return p;
}

/** Disable or enable every run button for the sea `choice`, each with its reason. */
export function updateSeaNeeds(choice) {
  if (!table) return;
  for (const [id, command] of Object.entries(BUTTON_COMMAND)) {
    const button = $(id);
    if (!button) continue;
    const short = !!button.closest('#run-bar');
    const why = seaNeed(command, choice, table, { short });
    if (why) button.dataset.seaNeed = why; else delete button.dataset.seaNeed;
    settle(button);
    if (REPEATS.has(id)) continue;
    const p = why || $(`${id}-need`) ? needLine(button) : null;
    if (!p) continue;
    p.textContent = why ?? '';
    p.hidden = !why;
    if (why && choice === 'irregular') p.append(' ', openProbability());
  }
}

/** A button that opens the “Probability (sea state)” tab of the Analyses. */
function openProbability() {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'small';
  b.textContent = 'Open the Probability tab';
  b.addEventListener('click', () => {
    $('tab-prob')?.click();
    $('analyses')?.scrollIntoView({ block: 'start' });
    $('tab-prob')?.focus({ preventScroll: true });
  });
  return b;
}
