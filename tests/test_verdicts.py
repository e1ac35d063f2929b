"""Each verdict rule returns every word of its vocabulary on constructed evidence, and reads only
evidence fixed in advance."""

import pytest

from sixpoint.study import labels as verdicts
from sixpoint.study.labels import CLAIM_VERDICTS, TABLE_VERDICTS


def test_the_table_rule_returns_every_word():
    made = {verdicts.table_verdict(p) for p in ([0.5, 0.06], [0.5, 0.049], [0.01, 0.02], None)}
    assert made == set(TABLE_VERDICTS)


def test_the_table_rule_passes_at_five_percent_exactly():
    assert verdicts.table_verdict([0.05]) == "reproduced"
    assert verdicts.table_verdict([0.0499]) == "not reproduced"


@pytest.mark.parametrize("bad", [[], [1.5], [-0.1]])
def test_the_table_rule_names_its_argument(bad):
    with pytest.raises(ValueError, match="`p_values`"):
        verdicts.table_verdict(bad)


def test_the_claim_rule_returns_every_word():
    made = {verdicts.claim_verdict(*e) for e in ((True, [True, True]), (False, [False]),
                                                 (True, [True, False]), (None, []))}
    assert made == set(CLAIM_VERDICTS)


def test_the_claim_rule_weighs_the_printed_numbers_and_each_simulation_alike():
    assert verdicts.claim_verdict(None, [True]) == "holds"
    assert verdicts.claim_verdict(False, [True]) == "undetermined"
    assert verdicts.claim_verdict(None, [False, False]) == "does not hold"


def test_the_method_rule_returns_both_its_words():
    assert {verdicts.method_verdict(e) for e in (True, False)} == {"reproduced", "not reproduced"}


def test_each_rule_is_one_line_that_names_its_words():
    assert set(verdicts.RULES) == {"the method", "a table", "a claim"}
    for words, rule in zip((("reproduced", "not reproduced"), TABLE_VERDICTS, CLAIM_VERDICTS),
                           verdicts.RULES.values()):
        assert "\n" not in rule and all(w in rule for w in words)
