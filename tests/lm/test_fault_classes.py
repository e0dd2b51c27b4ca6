"""Fault classes read only what the road to the model raised: text a model wrote never passes for an outage."""

import pytest

from csp.faults import TruncatedReply, classify

REPLY_THAT_SOUNDS_LIKE_AN_OUTAGE = ("connection refused; timed out; 401 invalid api key; you exceeded your current "
                                    "quota; credit balance is too low; name or service not known; [ssl: bad]")


@pytest.mark.parametrize("error", [RuntimeError, ValueError, KeyError])
def test_a_harness_error_quoting_a_reply_is_never_an_outage(error):
    fault = classify(error(f"a step-wise method built an illegal step: {REPLY_THAT_SOUNDS_LIKE_AN_OUTAGE}"))
    assert fault.reason == "harness_error" and fault.status is None


def test_a_harness_error_raised_while_handling_a_road_error_takes_the_road_errors_class():
    try:
        try:
            raise ConnectionRefusedError(111, "Connection refused")
        except OSError as road:
            raise RuntimeError(REPLY_THAT_SOUNDS_LIKE_AN_OUTAGE) from road
    except RuntimeError as exc:
        fault = classify(exc)
    assert fault.reason == "connection_refused"


def test_a_truncated_reply_stays_a_model_fault_whatever_it_says():
    try:
        try:
            raise TimeoutError("timed out")
        except TimeoutError:
            raise TruncatedReply(4096) from None
    except TruncatedReply as exc:
        fault = classify(exc)
    assert fault.kind == "model" and fault.reason == "truncated"
