//! One claim per output folder (issue #15, class 2): of many `firepath plan` processes started
//! together with the same `--out`, exactly one plans and writes; every other one ends at once
//! with one error line, and the folder holds exactly one run's files.

use std::process::Stdio;

mod common;

#[test]
fn of_many_concurrent_plans_into_one_folder_exactly_one_proceeds() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("shared-out");
    for round in 0..3 {
        let _ = std::fs::remove_dir_all(&out);
        let n = 8;
        let children: Vec<_> = (0..n)
            .map(|k| {
                common::command()
                    .args(["plan", "--figures", "none", "--iterations", "5"])
                    .args(["--seed", &(k + 1).to_string(), "--out"])
                    .arg(&out)
                    .current_dir(tmp.path())
                    .stdout(Stdio::piped())
                    .stderr(Stdio::piped())
                    .spawn()
                    .unwrap()
            })
            .collect();
        let runs: Vec<common::Run> = children
            .into_iter()
            .map(|c| c.wait_with_output().unwrap().into())
            .collect();
        let winners: Vec<usize> = (0..n).filter(|&k| runs[k].code == 0).collect();
        assert_eq!(
            winners.len(),
            1,
            "round {round}: exit codes {:?}; stderr {:?}",
            runs.iter().map(|r| r.code).collect::<Vec<_>>(),
            runs.iter().map(|r| &r.stderr).collect::<Vec<_>>()
        );
        for (k, run) in runs.iter().enumerate() {
            if k == winners[0] {
                continue;
            }
            // Busy while the winner runs, or not empty once it has finished.
            common::assert_error(run, &["output folder", "shared-out"]);
            assert!(
                run.stderr.contains("another firepath run is writing it")
                    || run.stderr.contains("is not empty"),
                "{}",
                run.stderr
            );
        }
        // The folder holds the winner's run (its seed) and nothing is left beside it.
        let run_json = std::fs::read_to_string(out.join("run.json")).unwrap();
        let seed = format!("--seed {} ", winners[0] + 1);
        assert!(run_json.contains(&seed), "{seed} not in {run_json}");
        let beside: Vec<String> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(beside, ["shared-out"], "round {round}");
    }
}
