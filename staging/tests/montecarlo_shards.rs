//! The Monte Carlos in shards: every split of the chunks, merged in any order, gives the single
//! run's result exactly (counts, moments, extremes, histogram), and a merge that lacks or repeats
//! a chunk is refused.

use staging::analytic::{Degradation, HOUR, StageStack};
use staging::exact::FuelModel;
use staging::montecarlo::{self, MonteCarloConfig, Partial, chunk_count};

/// Splits of `0..n` into contiguous shards: one, each chunk alone, uneven thirds.
fn splits(n: u64) -> Vec<Vec<std::ops::Range<u64>>> {
    vec![vec![0..n], (0..n).map(|k| k..k + 1).collect(), vec![0..1, 1..n / 2, n / 2..n]]
}

#[test]
fn delta_v_shards_merge_into_the_single_run() {
    let stack = StageStack::baseline().with_stages(5);
    // 5 chunks and a short last one.
    let cfg = MonteCarloConfig::new(4 * montecarlo::CHUNK_SAMPLES + 123, 7);
    let n = chunk_count(&cfg);
    assert_eq!(n, 5);
    let single =
        montecarlo::delta_v_distribution(&stack, FuelModel::Burned, 1250.0, &cfg, None).unwrap();
    for split in splits(n) {
        let mut parts: Vec<Partial> = split
            .iter()
            .flat_map(|r| {
                montecarlo::delta_v_distribution_shard(
                    &stack,
                    FuelModel::Burned,
                    1250.0,
                    &cfg,
                    r.clone(),
                )
                .unwrap()
            })
            .collect();
        parts.reverse();
        let merged =
            montecarlo::delta_v_distribution_merge(&stack, FuelModel::Burned, 1250.0, &cfg, parts)
                .unwrap();
        assert_eq!(merged, single, "{split:?}");
        assert_eq!(merged.summary.mean.to_bits(), single.summary.mean.to_bits());
        assert_eq!(merged.summary.std_dev.to_bits(), single.summary.std_dev.to_bits());
    }
    // A chunk missing, a chunk twice, a range past the end.
    let part = |r| {
        montecarlo::delta_v_distribution_shard(&stack, FuelModel::Burned, 1250.0, &cfg, r).unwrap()
    };
    let merge =
        |p| montecarlo::delta_v_distribution_merge(&stack, FuelModel::Burned, 1250.0, &cfg, p);
    assert!(merge(part(0..4)).unwrap_err().to_string().contains("every chunk 0..5 once"));
    let mut twice = part(0..5);
    twice.extend(part(4..5));
    assert!(merge(twice).is_err());
    // A chunk of another seed or target is refused.
    let other = MonteCarloConfig::new(cfg.samples, 8);
    let mut mixed = part(0..4);
    mixed.extend(
        montecarlo::delta_v_distribution_shard(&stack, FuelModel::Burned, 1250.0, &other, 4..5)
            .unwrap(),
    );
    assert!(merge(mixed).unwrap_err().to_string().contains("chunk of another run"));
    let mut target = part(0..4);
    target.extend(
        montecarlo::delta_v_distribution_shard(&stack, FuelModel::Burned, 1300.0, &cfg, 4..5)
            .unwrap(),
    );
    assert!(merge(target).is_err());
    assert!(
        montecarlo::delta_v_distribution_shard(&stack, FuelModel::Burned, 1250.0, &cfg, 3..6)
            .unwrap_err()
            .to_string()
            .contains("within 0..5")
    );
}

#[test]
fn hold_and_eject_shards_merge_into_the_single_comparison() {
    let stack = StageStack::baseline().with_stages(5);
    let d = Degradation {
        stage: 1,
        previous_firing_times: vec![],
        time_before_drop: 100.0 * HOUR,
        thrust_factor: 0.75,
    };
    let cfg = MonteCarloConfig::new(3 * montecarlo::CHUNK_SAMPLES + 5, 2020);
    let hold = 342.0 * HOUR;
    let single = montecarlo::hold_and_eject_comparison(
        &stack,
        &d,
        hold,
        FuelModel::Neglected,
        1250.0,
        &cfg,
        None,
    )
    .unwrap();
    for split in splits(chunk_count(&cfg)) {
        let shards = split
            .iter()
            .map(|r| {
                montecarlo::hold_and_eject_shard(
                    &stack,
                    &d,
                    hold,
                    FuelModel::Neglected,
                    1250.0,
                    &cfg,
                    r.clone(),
                )
                .unwrap()
            })
            .rev()
            .collect();
        let merged = montecarlo::hold_and_eject_merge(
            &stack,
            &d,
            hold,
            FuelModel::Neglected,
            1250.0,
            &cfg,
            shards,
        )
        .unwrap();
        assert_eq!(merged, single, "{split:?}");
    }
}
