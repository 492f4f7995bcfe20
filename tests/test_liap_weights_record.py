"""Which SAP-LIAP weights made a result is recorded: the batch folder's checked settings and the
files it names, so that rows of other weights are never mixed in."""

import hashlib
import json

import pytest

from sapcosim.cosim.batch import _differences, check_settings, fingerprint
from sapcosim.cosim.batch_config import ConfigError, load_config
from sapcosim.sap.gnn.model import WEIGHTS, WEIGHTS_ENV, weights_file, weights_record
from tests.helpers import add_row


def _config(tmp_path, planners: str):
    f = tmp_path / "b.toml"
    f.write_text(f'seeds = 1\nplanners = [{planners}]\nteams = [[1, 1]]\n'
                 '[[environments]]\nfamily = "bridges"\n')
    return load_config(f)


def test_the_record_names_the_file_and_its_digest(tmp_path, monkeypatch):
    monkeypatch.delenv(WEIGHTS_ENV, raising=False)
    assert weights_file() == WEIGHTS
    rec = weights_record()
    assert rec == {"file": str(WEIGHTS.resolve()),
                   "sha256": hashlib.sha256(WEIGHTS.read_bytes()).hexdigest()}
    other = tmp_path / "w.pt"
    other.write_bytes(b"not weights")
    monkeypatch.setenv(WEIGHTS_ENV, str(other))
    assert weights_record()["sha256"] == hashlib.sha256(b"not weights").hexdigest()
    assert weights_record(tmp_path / "none.pt")["sha256"] == "missing"


def test_a_batch_with_sap_liap_checks_the_weights(tmp_path, monkeypatch):
    monkeypatch.delenv(WEIGHTS_ENV, raising=False)
    assert "liap_weights_sha256" not in fingerprint(_config(tmp_path, '"sap-iap"'))
    cfg = _config(tmp_path, '"ctp", "sap-liap"')
    settings = fingerprint(cfg)
    assert settings["liap_weights_sha256"] == weights_record()["sha256"]
    # a folder from before the weights were recorded is continued as it always was
    legacy = {k: v for k, v in settings.items() if k != "liap_weights_sha256"}
    assert _differences(legacy, settings) == []
    out = tmp_path / "out"
    out.mkdir()
    (out / "batch.json").write_text(json.dumps({"settings": settings}))
    assert check_settings(cfg, out) == settings
    other = tmp_path / "w.pt"
    other.write_bytes(b"other weights")
    monkeypatch.setenv(WEIGHTS_ENV, str(other))
    assert check_settings(cfg, out)  # no SAP-LIAP row yet: none of another weights to mix
    add_row(out, "sap-liap")
    with pytest.raises(ConfigError, match="liap_weights_sha256"):
        check_settings(cfg, out)
    # a run of the other planners cannot make a SAP-LIAP row: the weights do not matter to it
    assert check_settings(cfg, out, planners=["ctp"])

