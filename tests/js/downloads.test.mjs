// The CSV the page writes (www/downloads.js): numbers stay numbers, text cannot start a formula.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { pageModule } from './core.mjs';

let D;
before(async () => { D = await pageModule('downloads.js'); });

test('a text cell starting with = + - @ tab or CR is defused; numbers are not', () => {
  assert.equal(D.csvCell('=HYPERLINK("http://x","y")'), '"\'=HYPERLINK(""http://x"",""y"")"');
  assert.equal(D.csvCell('+1+2'), '"\'+1+2"');
  assert.equal(D.csvCell('-2+3'), '"\'-2+3"');
  assert.equal(D.csvCell('@SUM(A1)'), '"\'@SUM(A1)"');
  assert.equal(D.csvCell('\t=1'), '"\'\t=1"');
  assert.equal(D.csvCell('\r=1'), '"\'\r=1"');
  assert.equal(D.csvCell('head 7.8 m/s'), '"head 7.8 m/s"');
  assert.equal(D.csvCell(-2.5), '-2.5');
  assert.equal(D.csvCell(0), '0');
  assert.equal(D.csvCell(1e-7), '1e-7');
  assert.equal(D.csvCell(NaN), '');
  assert.equal(D.csvCell(null), '');
  assert.equal(D.csvCell(undefined), '');
  assert.equal(D.csvCell(true), 'true');
});

test('the sweeps CSV: one row per run and position, a hostile run name defused', () => {
  const text = D.sweepCsv([{ name: '=cmd|\' /C calc\'!A0', crest_position: [0, 0.5], dynamic_angle_deg: [31.5, null],
    max_roll_deg: [32, -1.5], capsized: [false, true], t_moment_s: [10, 11], energy_balance_dynamic_angle_deg: 30 }]);
  const lines = text.trimEnd().split('\n');
  assert.equal(lines[0], 'run,crest_position,dynamic_angle_deg,max_roll_deg,capsized,t_moment_s,energy_balance_dynamic_angle_deg');
  assert.equal(lines[1], '"\'=cmd|\' /C calc\'!A0",0,31.5,32,false,10,30');
  assert.equal(lines[2], '"\'=cmd|\' /C calc\'!A0",0.5,,-1.5,true,11,30');
  for (const l of lines.slice(1)) assert.doesNotMatch(l, /^"?[=+\-@]/);
});

test('the time-series CSV: a header of the series names, negative numbers as numbers', () => {
  const text = D.seriesCsv({ series: { t_s: [0, 0.1], roll_deg: [-1.25, 2] } });
  assert.equal(text, 't_s,roll_deg\n0,-1.25\n0.1,2\n');
});

test('probability and roll statistics as CSV: the case, then each table with its header', async () => {
  const D = await pageModule('downloads.js');
  const r = {
    dynamic_angle_deg: [31.5, 28.25], seed: [7, 7], onset_index: [0, 1], t_moment_s: [100, 200],
    roll_at_onset_deg: [1.5, -2], capsized: [false, true], without_peak: [false, false],
    exceedance: [{ name: '30°', threshold_deg: 30, exceed: 1, n: 2, probability: 0.5, lower: 0.01, upper: 0.99, confidence: 0.95 }],
    convergence: [{ name: '30°', threshold_deg: 30, n: [1, 2], probability: [1, 0.5], lower: [0.02, 0.01], upper: [1, 0.99] }],
  };
  const scenario = { hull: '=cmd', sea_state: { hs_m: 4 } };
  const text = D.probabilityCsv(r, scenario, { onsets: 2 });
  const [head, samples, exceed, conv] = text.trim().split('\n\n');
  assert.equal(head.split('\n')[0], 'heelwave,scenario,options');
  // The scenario's JSON in one quoted cell (a hull named "=cmd" inside it is JSON, not a formula).
  assert.equal(head.split('\n')[1], `"probability","${JSON.stringify(scenario).replace(/"/g, '""')}","{""onsets"":2}"`);
  assert.deepEqual(samples.split('\n'), [
    'sample,seed,onset_index,t_moment_s,roll_at_onset_deg,dynamic_angle_deg,capsized,without_peak',
    '1,7,0,100,1.5,31.5,false,false', '2,7,1,200,-2,28.25,true,false']);
  assert.deepEqual(exceed.split('\n'), ['threshold,threshold_deg,exceed,n,probability,lower,upper,confidence', '"30°",30,1,2,0.5,0.01,0.99,0.95']);
  assert.deepEqual(conv.split('\n'), ['threshold,threshold_deg,n,probability,lower,upper', '"30°",30,1,1,0.02,1', '"30°",30,2,0.5,0.01,0.99']);
  const rs = { rayleigh: { shape: 2, scale_deg: 5, largest_in_an_hour_deg: 15 }, weibull: { shape: 1.8, scale_deg: 5.5, largest_in_an_hour_deg: 17 }, maxima_deg: [3, 4.5] };
  const [, fits, maxima] = D.rollStatsCsv(rs, scenario, { seeds: 1 }).trim().split('\n\n');
  assert.deepEqual(fits.split('\n'), ['fit,shape,scale_deg,largest_in_an_hour_deg', '"rayleigh",2,5,15', '"weibull",1.8,5.5,17']);
  assert.deepEqual(maxima.split('\n'), ['maximum,roll_maximum_deg', '1,3', '2,4.5']);
});
