"""Sweeps never unpickle a stranger's data: the local cluster listens on loopback with TLS and
certificates made for the run, a tls:// scheduler is reached with the given certificates, and
a client without them cannot talk to either."""

from __future__ import annotations

import logging
from pathlib import Path

import dask
import pytest
from distributed import Client, LocalCluster
from distributed.security import Security

from coordination.commands import sweep as sweep_cli
from coordination.sim.sweep.backends import DaskBackend, TlsFiles, remote_security

pytest.importorskip("cryptography")

# Whatever the machine's Dask configuration names: no certificate files.
NO_TLS_FILES = {
    "distributed.comm.tls.ca-file": None,
    "distributed.comm.tls.client.cert": None,
    "distributed.comm.tls.client.key": None,
}


def _square(x: int) -> int:
    return x * x


def _refused(address: str, security: Security | None) -> bool:
    try:
        with Client(address, timeout="3s", security=security):
            return False
    except (OSError, TimeoutError):
        return True


def test_local_cluster_uses_tls_on_loopback():
    with DaskBackend(local_workers=1, retries=0) as cluster:
        address = cluster.address
        assert address.startswith("tls://127.0.0.1:")
        workers = cluster._client.scheduler_info()["workers"]
        assert workers and all(w.startswith("tls://127.0.0.1:") for w in workers)
        done = list(cluster.run(_square, [3], key=str, retries=0))
        assert [d.value for d in done] == [9]
        # Another process on this machine, without the run's certificate: refused.
        assert _refused(address.replace("tls://", "tcp://"), None)
        assert _refused(address, Security.temporary())  # a certificate of its own: not signed


def _pem_files(folder: Path, security: Security) -> TlsFiles:
    """The in-memory certificate of ``security`` as the files a user would pass."""
    paths = []
    for name, text in (("ca.pem", security.tls_ca_file), ("cert.pem", security.tls_client_cert),
                       ("key.pem", security.tls_client_key)):  # fmt: skip
        path = folder / name
        path.write_text(text)
        paths.append(str(path))
    return TlsFiles(*paths)


def test_a_tls_scheduler_is_reached_with_the_given_certificates(tmp_path):
    security = Security.temporary()
    with LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None,
        host="127.0.0.1", protocol="tls://", security=security, silence_logs=logging.ERROR,
    ) as cluster:  # fmt: skip
        address = cluster.scheduler_address
        with DaskBackend(address, tls=_pem_files(tmp_path, security)) as backend:
            assert [d.value for d in backend.run(_square, [4], key=str, retries=0)] == [16]
        # It trusts the cluster's CA but holds a certificate the CA never signed.
        other = Security.temporary()
        rogue = Security(tls_ca_file=security.tls_ca_file, tls_client_cert=other.tls_client_cert,
                         tls_client_key=other.tls_client_key, require_encryption=True)  # fmt: skip
        assert _refused(address, rogue)


def test_certificates_must_go_with_tls_and_be_complete(tmp_path):
    files = _pem_files(tmp_path, Security.temporary())
    with pytest.raises(ValueError, match="tls:// scheduler, not tcp://"):
        remote_security("tcp://127.0.0.1:8786", files)
    assert remote_security("tcp://127.0.0.1:8786", TlsFiles()) is None
    with pytest.raises(ValueError, match="needs the key file too"):
        remote_security("tls://127.0.0.1:8786", TlsFiles(files.ca_file, files.cert))
    with pytest.raises(ValueError, match="no such file"):
        remote_security("tls://h:1", TlsFiles(files.ca_file, files.cert, str(tmp_path / "x")))
    with dask.config.set(NO_TLS_FILES):
        with pytest.raises(ValueError, match="--tls-ca-file, --tls-cert and --tls-key"):
            remote_security("tls://127.0.0.1:8786", TlsFiles())
    made = remote_security("tls://127.0.0.1:8786", files)
    assert made.require_encryption and made.tls_client_key == files.key


def test_cli_refuses_a_tls_scheduler_without_certificates(tmp_path, capsys):
    sweep = Path(__file__).parent / "data" / "small.yaml"
    argv = [str(sweep), "--out", str(tmp_path / "o"), "-q", "--scheduler", "tls://127.0.0.1:9"]
    with dask.config.set(NO_TLS_FILES):
        assert sweep_cli.main(argv) == 1
    assert "needs --tls-ca-file" in capsys.readouterr().err
    assert sweep_cli.main([str(sweep), "--out", str(tmp_path / "o"), "--tls-key", "k.pem"]) == 1
    assert "are for --scheduler tls://" in capsys.readouterr().err
