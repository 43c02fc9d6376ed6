//! A probability run split over workers (the page's pool): the shares (`part` {index,
//! count}) merged by `probability_merge` give exactly the whole run's samples and numbers,
//! whatever the order of the shares; an incomplete or mixed set of shares is refused; the
//! exceedance curve's confidence band holds the fraction of samples above each angle.
//! The watched run (`probability_watched`, the page's progress) reports each realisation's
//! record from its first hundredth to 1 before that realisation's onsets, and gives the same
//! numbers to the last bit.

use heelwave::api;
use heelwave::requests::ProbabilityPart;
use heelwave::scenario::Scenario;

const SMALL: &str =
    r#"{"sea_state":{"hs_m":4,"tp_s":9,"component_count":20,"seed":3},"heeling":{"lever_m":0.3}}"#;

fn request(part: Option<ProbabilityPart>) -> api::ProbabilityRequest {
    api::ProbabilityRequest {
        onsets: 7,
        seeds: 2,
        record_s: 90.0,
        thresholds_deg: vec![20.0],
        part,
        ..Default::default()
    }
}

#[test]
fn the_merged_shares_are_the_whole_run() {
    let s = Scenario::from_json(SMALL).unwrap();
    let whole = api::probability(&s, &request(None), None, &mut |_, _| {}).unwrap();
    assert_eq!(
        whole.onset_index,
        vec![0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6]
    );
    for count in [2, 3] {
        let mut parts: Vec<_> = (0..count)
            .map(|index| {
                let r = request(Some(ProbabilityPart { index, count }));
                api::probability(&s, &r, None, &mut |_, _| {}).unwrap()
            })
            .collect();
        // Each share holds its onsets of both seeds, at the whole run's instants.
        for (k, p) in parts.iter().enumerate() {
            assert!(
                p.onset_index.iter().all(|i| i % count == k),
                "{:?}",
                p.onset_index
            );
            for (j, t) in p.t_moment_s.iter().enumerate() {
                let i = p.onset_index[j] + if p.seed[j] == 3 { 0 } else { 7 };
                assert_eq!(*t, whole.t_moment_s[i]);
                assert_eq!(p.dynamic_angle_deg[j], whole.dynamic_angle_deg[i]);
            }
        }
        parts.reverse();
        let m = api::probability_merge(&parts).unwrap();
        assert_eq!(m.part, None);
        assert_eq!(m.t_moment_s, whole.t_moment_s);
        assert_eq!(m.seed, whole.seed);
        assert_eq!(m.onset_index, whole.onset_index);
        assert_eq!(m.capsized, whole.capsized);
        for (a, b) in m.dynamic_angle_deg.iter().zip(&whole.dynamic_angle_deg) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        assert_eq!(m.exceedance.len(), whole.exceedance.len());
        for (a, b) in m.exceedance.iter().zip(&whole.exceedance) {
            assert_eq!(
                (a.name.as_str(), a.exceed, a.n),
                (b.name.as_str(), b.exceed, b.n)
            );
            assert!((a.lower - b.lower).abs() < 1e-12 && (a.upper - b.upper).abs() < 1e-12);
        }
        for (a, b) in m.convergence.iter().zip(&whole.convergence) {
            assert_eq!(a.n, b.n);
            assert_eq!(a.probability, b.probability);
        }
        assert_eq!(m.histogram_counts, whole.histogram_counts);
        assert_eq!(
            m.exceedance_curve_probability,
            whole.exceedance_curve_probability
        );
        // The shares' work adds up to more than the whole (each runs every realisation).
        assert!(m.stats.rhs_evaluations > whole.stats.rhs_evaluations);
        // A share missing, or a share twice, is refused.
        let e = api::probability_merge(&parts[1..]).unwrap_err().to_string();
        assert!(e.contains("every share"), "{e}");
        let mut twice = parts.clone();
        twice[0] = parts[1].clone();
        assert!(api::probability_merge(&twice).is_err());
    }
}

#[test]
fn the_band_holds_the_fraction_above_each_angle_and_parts_are_checked() {
    let s = Scenario::from_json(SMALL).unwrap();
    let p = api::probability(&s, &request(None), None, &mut |_, _| {}).unwrap();
    let n = p.dynamic_angle_deg.len();
    assert_eq!(p.exceedance_band_deg.len(), n);
    for ((x, lo), hi) in p
        .exceedance_band_deg
        .iter()
        .zip(&p.exceedance_band_lower)
        .zip(&p.exceedance_band_upper)
    {
        let above = p.dynamic_angle_deg.iter().filter(|a| *a > x).count() as f64 / n as f64;
        assert!(*lo <= above && above <= *hi, "{x}: {lo} ≤ {above} ≤ {hi}");
        assert!(hi - lo > 0.05, "an interval from 14 samples is wide");
    }
    for (part, field) in [
        (ProbabilityPart { index: 2, count: 2 }, "`part.index`"),
        (ProbabilityPart { index: 0, count: 8 }, "`part.count`"),
    ] {
        let e = api::probability(&s, &request(Some(part)), None, &mut |_, _| {})
            .unwrap_err()
            .to_string();
        assert!(e.contains(field), "{e}");
    }
}

#[test]
fn the_watched_run_reports_its_records_before_their_onsets_and_gives_the_same_numbers() {
    use std::sync::Mutex;
    let s = Scenario::from_json(SMALL).unwrap();
    let whole = api::probability(&s, &request(None), None, &mut |_, _| {}).unwrap();
    // Every report in order: ('r', realisation, fraction) or ('o', onsets done, 0).
    let log = Mutex::new(Vec::<(char, usize, f64)>::new());
    let watched = api::probability_watched(
        &s,
        &request(None),
        None,
        &mut |d, _| log.lock().unwrap().push(('o', d, 0.0)),
        &mut |k, f| log.lock().unwrap().push(('r', k, f)),
    )
    .unwrap();
    assert_eq!(watched.t_moment_s, whole.t_moment_s);
    assert_eq!(watched.dynamic_angle_deg, whole.dynamic_angle_deg);
    let log = log.into_inner().unwrap();
    for k in 0..2 {
        let records: Vec<f64> = log
            .iter()
            .filter(|e| e.0 == 'r' && e.1 == k)
            .map(|e| e.2)
            .collect();
        // Many steps of the record, each a hundredth more, the last one 1.
        assert!(records.len() > 20, "realisation {k}: {records:?}");
        assert!(records.windows(2).all(|w| w[1] > w[0]), "{records:?}");
        assert_eq!(records.last(), Some(&1.0));
        // The record of realisation k ends before its first onset (7 onsets a realisation)
        // and after the last onset of the one before.
        let end = log.iter().position(|e| *e == ('r', k, 1.0)).unwrap();
        let first_onset = log
            .iter()
            .position(|e| *e == ('o', 7 * k + 1, 0.0))
            .unwrap();
        assert!(end < first_onset, "{log:?}");
        if k > 0 {
            let last_before = log.iter().position(|e| *e == ('o', 7 * k, 0.0)).unwrap();
            let start = log.iter().position(|e| e.0 == 'r' && e.1 == k).unwrap();
            assert!(last_before < start, "{log:?}");
        }
    }
}
