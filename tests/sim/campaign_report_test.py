#!/usr/bin/env python3
"""The campaign aggregator's arithmetic against values worked out by hand."""

import json
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import campaign_report as cr  # noqa: E402


class Wilson(unittest.TestCase):
    def test_half_of_ten(self):
        # p = 0.5, z^2 = 3.841459: centre 0.5; half = z/(1 + z^2/10) * sqrt(0.025 + z^2/400)
        # = 1.959964/1.384146 * sqrt(0.034604) = 1.416009 * 0.186021 = 0.263407.
        lo, hi = cr.wilson_interval(5, 10)
        self.assertAlmostEqual(lo, 0.236593, places=5)
        self.assertAlmostEqual(hi, 0.763407, places=5)

    def test_all_and_none(self):
        # k = n: p = 1, the square root is z/(2n), so lo = n/(n + z^2) = 10/13.841459 = 0.722467;
        # k = 0 mirrors it: hi = z^2/(n + z^2) = 0.277533.
        self.assertAlmostEqual(cr.wilson_interval(10, 10)[0], 0.722467, places=5)
        self.assertAlmostEqual(cr.wilson_interval(10, 10)[1], 1.0, places=12)
        self.assertAlmostEqual(cr.wilson_interval(0, 10)[1], 0.277533, places=5)
        self.assertAlmostEqual(cr.wilson_interval(0, 10)[0], 0.0, places=12)


class Quantiles(unittest.TestCase):
    def test_one_to_ten(self):
        values = [7, 3, 10, 1, 5, 9, 2, 8, 4, 6]  # order must not matter
        self.assertAlmostEqual(cr.quantile(values, 0.5), 5.5)   # between the 5th and 6th
        self.assertAlmostEqual(cr.quantile(values, 0.9), 9.1)   # position 8.1: 9 + 0.1 * (10 - 9)

    def test_odd_count_and_single(self):
        self.assertEqual(cr.quantile([4, 1, 3], 0.5), 3)
        self.assertEqual(cr.quantile([2.5], 0.9), 2.5)
        self.assertIsNone(cr.quantile([], 0.5))


class Failures(unittest.TestCase):
    def test_seed_ranges(self):
        self.assertEqual(cr.seed_ranges([10, 1, 2, 3, 7, 9]), "1-3, 7, 9-10")
        self.assertEqual(cr.seed_ranges([4]), "4")

    def test_same_reason_shares_a_line(self):
        runs = [{"condition": "c", "seed": s, "success": False, "failure_reason": why}
                for s, why in ((1, "timed out"), (2, "timed out"), (4, "timed out"), (3, "crashed"))]
        self.assertEqual(cr.failures_list(cr.load(json.dumps(r) for r in runs)),
                         "- c, seeds 1-2, 4: timed out\n- c, seed 3: crashed")


class Report(unittest.TestCase):
    def runs(self):
        phases = [{"name": "takeoff", "success": True, "start_s": 0.0, "end_s": 2.0},
                  {"name": "sonar_landing", "success": True, "start_s": 2.0, "end_s": 50.0}]
        ok = {"condition": "c", "seed": 2, "exit_code": 0, "success": True, "failure_reason": "",
              "phases": phases, "platform_touchdown_error_m": 0.1, "nees_attitude_mean": None}
        bad = {"condition": "c", "seed": 1, "exit_code": 1, "success": False,
               "failure_reason": "sonar_landing not completed",
               "phases": [phases[0], dict(phases[1], success=False, end_s=None)],
               "platform_touchdown_error_m": None, "nees_attitude_mean": None}
        return [json.dumps(bad), json.dumps(ok)]

    def test_counts_figures_and_failures(self):
        text = cr.report(cr.load(self.runs()))
        self.assertIn("| c | 1/2 (50.0 %) | 9.5-90.5 % | takeoff 2/2, sonar_landing 1/2 |", text)
        self.assertIn("| platform_touchdown_error_m | 0.100 / 0.100 (1) |", text)
        self.assertIn("| phase takeoff duration_s | 2.000 / 2.000 |", text)
        self.assertIn("- c, seed 1: sonar_landing not completed", text)
        # Outcomes and identities are not figures; an absent (null) figure is not one either.
        self.assertNotIn("\n| seed |", text)
        self.assertNotIn("\n| success |", text)
        self.assertNotIn("nees_attitude_mean", text)


class Outcomes(unittest.TestCase):
    def test_counts_per_outcome_in_the_referees_order(self):
        # Three successes, one crash, one run from before outcomes existed; the crash is listed
        # after success (the referee's order), the run without one as "none".
        outcomes = ["crash", "success", None, "success", "success"]
        runs = [{"condition": "c", "seed": k + 1, "success": o == "success", "failure_reason": "", "phases": []}
                for k, o in enumerate(outcomes)]
        for r, o in zip(runs, outcomes):
            if o:
                r["outcome"] = o
        text = cr.report(cr.load(json.dumps(r) for r in runs))
        self.assertIn("| 3/5 (60.0 %) |", text)
        self.assertIn("|  | success 3, crash 1, none 1 |", text)


class TruckFigures(unittest.TestCase):
    def test_landing_figures_get_median_and_p90(self):
        # Three runs: 20, 30, 40 s from first detection to touchdown; median 30, p90 at position
        # 0.9 * 2 = 1.8: 30 + 0.8 * (40 - 30) = 38. Aborts 0, 0, 3: median 0, p90 0.8 * 3 = 2.4.
        # Near RMS 0.2 and 0.4 (the third run has none): median 0.3, p90 0.2 + 0.9 * 0.2 = 0.38.
        values = ((20.0, 0, 0.2), (30.0, 0, 0.4), (40.0, 3, None))
        runs = [{"condition": "c", "seed": k + 1, "success": True, "failure_reason": "", "phases": [],
                 "first_detection_to_touchdown_s": t, "aborted_descents": a, "tracking_rms_near_m": near}
                for k, (t, a, near) in enumerate(values)]
        text = cr.report(cr.load(json.dumps(r) for r in runs))
        self.assertIn("| first_detection_to_touchdown_s | 30.00 / 38.00 |", text)
        self.assertIn("| aborted_descents | 0.000 / 2.400 |", text)
        self.assertIn("| tracking_rms_near_m | 0.300 / 0.380 (2) |", text)


if __name__ == "__main__":
    unittest.main()
