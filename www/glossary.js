// The page's glossary: every term the page shows, in a sentence or two for a student, with
// the section of the model's description (model.html, rendered from docs/model.md) that
// says more. The help layer lists them (index.html #glossary); results and table rows get
// the sentence as their tooltip and a link to the entry. Pure data and lookups
// (tests/js/glossary.test.mjs holds every label the page shows to an entry).

/** [term, sentence, model.html section or null]. */
export const TERMS = [
  ['Dynamic angle', 'The first peak of the roll after the heeling moment is switched on: how far the ship swings before it first comes back. Larger than the static angle, because the ship gathers speed on its way there; a wave can make it larger or smaller than in still water.', 'dynamic-angle'],
  ['Static angle', 'The heel at which the righting lever GZ equals the heeling lever in still water: where the ship would settle if the moment were applied slowly.', 'energy-balance'],
  ['Largest roll', 'The largest roll over the whole run. It can exceed the dynamic angle when the wave keeps pumping energy into the roll (parametric roll), or when later swings grow.', 'dynamic-angle'],
  ['Mean roll (2nd half)', 'The average roll over the second half of the run: the heel the ship oscillates about once the first swing has died down, close to the static angle.', null],
  ['Still-water energy balance', 'The dynamic angle of the classic rule construction: where the work of a suddenly applied moment equals the energy stored by the righting moment, in still water, without damping. The reference line of every result.', 'energy-balance'],
  ['Moment on at', 'The time at which the heeling moment is switched on (the onset), after the start-up has settled the ship in the wave.', 'crest-position'],
  ['Peak at', 'The time of the first roll peak after the onset: where the dynamic angle is read.', 'dynamic-angle'],
  ['Crest position', 'Where the wave crest is along the hull when the moment is switched on, as x/Lpp from the aft perpendicular: 0 at AP, 1 at FP, 0.494 at the centre of gravity of DTMB 5415.', 'crest-position'],
  ['Heeling lever', 'The heeling moment divided by the ship’s weight Δ g, in metres: the curve drawn against GZ.', 'heeling-moment'],
  ['Heeling moment', 'The steady moment that heels the ship (a gust of wind, shifted cargo, a turn), in kN·m: Δ g times the lever.', 'heeling-moment'],
  ['GMt', 'Transverse metacentric height: how stiff the ship is against small heel. GZ ≈ GMt sin φ near upright.', 'still-water-stability'],
  ['Natural roll period', 'The time of one free roll oscillation of the upright ship, 2π kxx / √(g GMt) with the added inertia in kxx.', 'roll-damping'],
  ['Encounter frequency', 'How often the ship meets a wave crest, changed from the wave frequency ω by the ship’s speed: larger in head sea, smaller in following sea.', 'regular-waves'],
  ['Wave length λ', 'The distance from crest to crest, 2π g/ω² in deep water.', 'regular-waves'],
  ['Wave height H', 'Crest to trough. Given by H itself or by the steepness H/λ (1/7 is the breaking limit).', 'regular-waves'],
  ['Capsize angle', 'The heel beyond which the ship does not come back: the vanishing angle of the still-water GZ curve, where the run is called a capsize.', 'still-water-stability'],
  ['Start-up until', 'The ship is settled in the wave first (the wave ramped in, heave and pitch steady) before the moment; the end of that start-up.', 'wave-ramp'],
  ['Integrator steps', 'Accepted (and rejected) time steps of the adaptive integrator: a measure of the work a run took.', 'integration'],
  ['Time-domain mesh', 'What an imported mesh (STL, GDF) runs on: the file’s own facets, or the mesh cut into evenly spaced sections and panelled at the panel density, a few thousand panels instead of every facet of a scan. The line under the field gives the panels and what the cut changes against the full mesh (volume, draft, GMt, GZ at 30°).', 'pressure-model'],
  ['Panel density', 'How finely a hull given by sections (.hull.json, or an imported mesh cut into sections) is cut into panels: coarse is what the time domain uses; finer panels change the hydrostatics by a fraction of a per cent and cost time.', 'pressure-model'],
  ['Radiation and diffraction', 'How the hull disturbs the wave and makes waves of its own when it moves: added mass and wave damping (radiation), and the wave’s scattering (diffraction). Strip theory computes them from the hull; “none” leaves them out.', 'hydrodynamic-sources'],
  ['Strip theory', 'Radiation and diffraction computed from the hull’s sections (added mass and wave damping per section, summed along the hull). Needs nothing but the hull.', 'strip-theory'],
  ['None (Froude–Krylov only)', 'No radiation or diffraction: the wave pressure on the hull as if the hull did not disturb the wave, plus the hydrostatics. The paper’s simplest model.', 'hydrodynamic-sources'],
  ['Lpp', 'Length between perpendiculars: from the aft perpendicular (AP, at the rudder stock) to the forward one (FP, at the stem on the waterline).', 'frames-and-state'],
  ['Displacement Δ', 'The ship’s mass (t), equal to the mass of the water it displaces.', 'still-water-stability'],
  ['Crest position at the onset', 'Where the wave crest is along the hull when the moment is switched on, as x/Lpp from the aft perpendicular: 0 at AP, 1 at FP.', 'crest-position'],
  ['Draft', 'Depth of the keel below the waterline; AP / FP at the two perpendiculars, their difference the trim.', 'still-water-stability'],
  ['Trim', 'The difference between the drafts at AP and FP, as an angle (bow up positive).', 'still-water-stability'],
  ['KG', 'Height of the centre of gravity G above the baseline (keel). A higher G means less stability.', 'still-water-stability'],
  ['LCG', 'Longitudinal position of G, from the aft perpendicular.', 'still-water-stability'],
  ['LCB', 'Longitudinal centre of buoyancy, from AP: under LCG when the ship floats at rest.', 'still-water-stability'],
  ['LCF', 'Longitudinal centre of flotation (of the waterplane), from AP: the ship trims about it.', 'still-water-stability'],
  ['KB', 'Height of the centre of buoyancy B above the baseline.', 'still-water-stability'],
  ['BMt', 'Transverse metacentric radius, the waterplane’s transverse inertia over the displaced volume.', 'still-water-stability'],
  ['KMt', 'Height of the transverse metacentre above the baseline, KB + BMt; GMt = KMt − KG.', 'still-water-stability'],
  ['GML', 'Longitudinal metacentric height: the stiffness against trim.', 'still-water-stability'],
  ['Waterplane area', 'Area of the hull’s section at the waterline.', 'still-water-stability'],
  ['Wetted area', 'Area of the hull surface under water.', 'still-water-stability'],
  ['CB / CP / CM', 'Block, prismatic and midship-section coefficients: how full the hull is compared with a box, a prism of its midship section, and a rectangle.', 'still-water-stability'],
  ['kxx', 'Roll radius of gyration in water (added inertia included): the roll inertia is Δ kxx².', 'equations-of-motion'],
  ['kyy', 'Pitch radius of gyration in air.', 'equations-of-motion'],
  ['Roll damping α', 'Linear roll damping (1/s), the term 2α I φ̇ of the roll equation; fitted from a decay test in “Analyses”.', 'roll-damping'],
  ['Roll damping β', 'Quadratic roll damping (1/rad), the term β I |φ̇| φ̇; fitted with α.', 'roll-damping'],
  ['Steepness H/λ', 'Wave height over wave length. The paper uses 1/50 and 1/40; waves break at about 1/7.', 'regular-waves'],
  ['Head sea', 'Waves coming from ahead (heading 180°).', 'regular-waves'],
  ['Following sea', 'Waves coming from astern (heading 0°): the crest can stay along the hull for long, and the ship rolls furthest.', 'regular-waves'],
  ['Froude number', 'V/√(g Lpp): the ship’s speed against its length; the wave system it makes scales with it.', 'speed-control'],
  ['GZ curve', 'The righting lever against heel in still water: the righting moment is Δ g GZ.', 'still-water-stability'],
  ['Dynamic lever', 'The area under the GZ curve up to a heel (m·rad): the energy stored by the righting moment; the energy balance compares it with the heeling lever’s work.', 'energy-balance'],
  ['Deck-edge immersion', 'The heel at which the deck edge at midships reaches the water: beyond it GZ grows more slowly.', 'still-water-stability'],
  ['Vanishing angle', 'The heel where GZ comes back to zero: beyond it the ship capsizes.', 'still-water-stability'],
  ['Step', 'The moment is switched on and kept on.', 'heeling-moment'],
  ['Pulse', 'The moment is switched off after a number of natural roll periods (a gust).', 'heeling-moment'],
  ['Sweep', 'The same case run for many crest positions at the onset, to find where the crest makes the ship roll furthest (the paper’s Figs. 13–16).', 'crest-position'],
  ['Largest dynamic angle', 'The largest dynamic angle of the sweep, and the crest position at the onset that gives it: the worst place for the crest to be when the moment strikes.', 'crest-position'],
  ['Smallest', 'The smallest dynamic angle of the sweep, and the crest position that gives it.', 'crest-position'],
  ['Positions above', 'How many crest positions of the sweep give a dynamic angle above the still-water energy balance: where the wave makes the roll worse than the rules’ construction.', 'energy-balance'],
  ['Capsizes', 'How many runs of the sweep passed the capsize angle.', 'still-water-stability'],
  ['Time', 'How long the sweep took, and on how many workers (each position is a run of its own).', null],
  ['Stability criteria', 'The verdicts of the stability rules on this loading: IS Code 2008 Part A 2.2 (general criteria on the GZ curve), 2.3 (severe wind and rolling, the weather criterion), 3.1 (passenger crowding, when asked for), and the Level 1 checks of the second generation criteria (MSC.1/Circ.1627) for pure loss of stability and parametric roll. Each row gives the value, the required value and the margin.', null],
  ['Margin', 'How far the value is beyond the required value of its rule, in the rule’s unit: negative when the rule fails.', null],
  ['Weather criterion', 'IS Code 2.3: the ship heeled by a steady wind (lever lw1, angle φ0) and rolled to windward by φ1 is hit by a gust (lw2 = 1.5 lw1). Area b, the righting energy left, must be at least area a, the gust’s excess work.', null],
  ['Area a', 'In the weather criterion, the area between the gust lever lw2 and the GZ curve from the heel rolled to windward (φ0 − φ1) to where they cross: the gust’s work the ship must absorb.', null],
  ['Area b', 'In the weather criterion, the area between the GZ curve and the gust lever lw2 from their crossing to φ2 (the downflooding angle, 50° or the second crossing, the least): the righting energy in reserve.', null],
  ['φ0', 'Heel under the steady wind lever lw1 (IS Code 2.3): at most 16° or 80 % of the deck-edge immersion angle, the less.', null],
  ['φ1', 'The roll to windward of the weather criterion, from the ship’s roll period, beam, draught and bilge keels (IS Code 2.3.4).', null],
  ['φ2', 'Where area b ends: the downflooding angle, 50° or the second crossing of lw2 with GZ, whichever is least.', null],
  ['Free-surface moment', 'The moment of the slack tanks’ free surfaces (t·m). The fluid shifts when the ship heels, as if G were higher by FSM/Δ: heelwave raises KG by it in every result.', null],
  ['Downflooding angle', 'The heel at which openings that cannot be closed weathertight go under water. The rules’ areas stop there; blank when not known (the areas then run to 40° and 50°).', null],
  ['Windage area', 'The projected lateral area of the ship above the waterline (m²), for the wind lever of the weather criterion.', null],
  ['Windage height', 'Height of the centre of the windage area above the waterline (m): the wind lever is measured from it down to half the draught.', null],
  ['Bilge-keel area', 'Total area of the bilge keels (m²): they damp the roll, so the weather criterion’s roll angle φ1 is smaller (factor k) and the parametric-roll check changes.', null],
  ['Service speed', 'The ship’s service speed, for the Froude number of the pure-loss-of-stability check (it applies above Fn 0.24).', null],
  ['Passengers crowding', 'The number of passengers of IS Code 3.1 who crowd to one side (75 kg each by the Code’s standard), and how far their common centre moves: the heel must stay at most 10°.', null],
  ['Crowding shift', 'How far the crowding passengers’ common centre moves towards the side (m).', null],
  ['Heeling cause', 'Where the heeling moment comes from: a given moment, the weather criterion’s wind, a weight shifted across, a crane lifting over the side (which also raises G), or passengers crowding. Each is a lever curve over heel, not only a number at upright.', 'heeling-moment'],
  ['Study mode', '“Sized for a dynamic angle”: the page finds the steady moment that gives this dynamic angle in still water for the loading shown, and re-sizes it whenever the loading changes. A study of the wave’s effect, not a what-if for a fixed moment.', 'energy-balance'],
  ['Weight', 'The weight moved across the ship, or lifted by the crane (t).', 'heeling-moment'],
  ['Moved across by', 'How far the weight moves across the ship (m, positive to starboard): the lever is w·d·cos φ/Δ.', 'heeling-moment'],
  ['Boom head height', 'Height above the baseline of the boom head the load hangs from (m): a hanging load acts there, so lifting it raises G.', 'heeling-moment'],
  ['Outreach of the boom head', 'Distance of the boom head from the centreline (m, positive to starboard): the lever is w·(outreach − y)·cos φ/Δ.', 'heeling-moment'],
  ['Load KG before the lift', 'Height of the load’s centre above the baseline while it rests on deck or in the hold (m).', 'heeling-moment'],
  ['Load off centreline before', 'Distance of the load’s centre from the centreline before the lift (m, positive to starboard).', 'heeling-moment'],
  ['Hull from dimensions', 'A hull made from principal dimensions (Lpp, B, T, depth) and form coefficients: the generalised Wigley parametric form, or a parent hull (DTMB 5415, the box barge, a cargo form) scaled to them; it matches the asked displacement, CB and CM within 0.5 %.', null],
  ['Form', 'How the hull from dimensions is made: the parametric form, or a parent hull scaled to the dimensions.', null],
  ['Length Lpp', 'Length between perpendiculars of the hull from dimensions (m).', 'frames-and-state'],
  ['Beam B', 'Waterline breadth at the design draught (m).', null],
  ['Design draught T', 'The draught the form coefficients are given at (m).', null],
  ['Depth D', 'Moulded depth, keel to deck at the side (m): it sets the deck-edge angle.', null],
  ['Block coefficient CB', 'Displaced volume over L·B·T at the design draught: how full the hull is compared with a box.', 'still-water-stability'],
  ['Midship coefficient CM', 'Midship section area over B·T: how square the midship section is.', 'still-water-stability'],
  ['Parallel middle body', 'Length of the hull with constant section at midships, as a fraction of Lpp (parametric form).', null],
  ['Lpp of the mesh', 'The length between perpendiculars of an STL or GDF mesh, which a mesh does not carry: blank takes its waterline length, and the notes say so.', 'frames-and-state'],
  ['AP at mesh x', 'Where the aft perpendicular is, in the mesh’s own x: LCG and crest positions are measured from it.', 'frames-and-state'],
  ['Moment cause', 'Where the heeling moment of this run comes from, in the core’s words.', 'heeling-moment'],
  ['Gust', 'The weather criterion’s sequence: the ship heeled by the steady wind and rolled to windward is hit by the gust lever lw2 = 1.5 lw1.', 'heeling-moment'],
  ['First swing', 'A sweep that stops each run after its first roll peak: the dynamic angle needs no more. “Follow each run to its end” gives the largest roll as well.', 'dynamic-angle'],
];

/** The id of a term's glossary entry (#g-dynamic-angle). */
export function termId(term) {
  return `g-${term.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '')}`;
}

/** The entry of the term a label starts with (the longest such term), or null. */
export function lookup(label) {
  const l = String(label).toLowerCase();
  let best = null;
  for (const t of TERMS) {
    const k = t[0].toLowerCase();
    if (l.startsWith(k) && (!best || k.length > best[0].length)) best = t;
  }
  return best ? { term: best[0], text: best[1], model: best[2], id: termId(best[0]) } : null;
}
