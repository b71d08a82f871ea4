"""The ``vda5050`` subcommand: its options and what it prints (:mod:`.bridge` does it)."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_command(sub) -> None:
    from agvsumo.cli.argtypes import duration, positive_int, rate, seed, setting
    from agvsumo.vda5050.messages import VERSIONS

    p = sub.add_parser("vda5050", help="the scenario's AGVs as VDA 5050 vehicles on MQTT")
    p.add_argument("scenario", type=Path, help="a .sumocfg (agvsumo's, or one drawn in netedit)")
    p.add_argument("--broker", default="mqtt://127.0.0.1:1883", metavar="mqtt[s]://HOST:PORT",
                   help="the MQTT broker (default mqtt://127.0.0.1:1883; mqtts://: TLS, port "
                   "8883 by default)")  # fmt: skip
    add_security(p)
    p.add_argument("--manufacturer", default="agvsumo", help="the topics' manufacturer")
    p.add_argument("--interface", default="uagv", help="the topics' interface (default uagv)")
    p.add_argument("--agvs", type=positive_int, default=None, help="fleet size: serial "
                   "numbers agv0 .. agvN-1 (default: the scenario's)")  # fmt: skip
    p.add_argument("--speed-factor", type=rate, default=1.0, metavar="X", help="simulated "
                   "seconds per wall second (default 1; 0: as fast as it goes)")  # fmt: skip
    p.add_argument("--vda-version", default="2.1.0", choices=VERSIONS,
                   help="the messages' version field (default 2.1.0)")  # fmt: skip
    p.add_argument("--visualization", type=rate, default=1.0, metavar="S", help="wall "
                   "seconds between visualization messages (default 1; 0: none)")  # fmt: skip
    p.add_argument("--duration", type=duration, default=None, help="simulated seconds "
                   "(default: until Ctrl-C or SIGTERM)")  # fmt: skip
    p.add_argument("--set", type=setting, action="append", default=[], metavar="NAME=VALUE",
                   help="a run setting (dwell, battery, ...; repeatable)")  # fmt: skip
    p.add_argument("--action", type=setting, action="append", default=[],
                   metavar="NAME=ACTION", help="an actionType that runs pick, drop, "
                   "startCharging or stopCharging (repeatable; openTCS's Load cargo, Unload "
                   "cargo and CHARGE are known)")  # fmt: skip
    p.add_argument("--unknown-actions", choices=("reject", "fail"), default="reject",
                   help="an order with other actions: rejected with an orderError (6.6.4.2, "
                   "the default), or taken and those actions FAILED")  # fmt: skip
    p.add_argument("--seed", type=seed, default=0, help="SUMO's seed (default 0)")
    p.add_argument("--out", type=Path, default=None, help="folder for what run --out writes "
                   "and orders.csv")  # fmt: skip
    p.add_argument("--positions-every", type=rate, default=1.0, metavar="S",
                   help="with --out: simulated seconds between samples of positions.csv "
                   "(default 1; 0: none)")  # fmt: skip
    p.set_defaults(func=cmd_vda5050)


def add_security(p) -> None:
    """TLS and the login: the password never on the command line."""
    g = p.add_argument_group("TLS and login (with mqtts://)")
    g.add_argument("--ca", type=Path, metavar="FILE", help="CA bundle (PEM) to trust for the "
                   "broker's certificate (default: the system's trust store)")  # fmt: skip
    g.add_argument("--cert", type=Path, metavar="FILE", help="client certificate (PEM), with --key")
    g.add_argument("--key", type=Path, metavar="FILE", help="its private key (PEM, no passphrase)")
    g.add_argument("--insecure", action="store_true", help="check neither the broker's "
                   "certificate nor its host name (tests only)")  # fmt: skip
    g.add_argument("--username", metavar="NAME", help="log in as NAME (every AGV)")
    g.add_argument("--password-env", metavar="VAR", help="the password is in environment "
                   "variable VAR")  # fmt: skip
    g.add_argument("--password-file", type=Path, metavar="FILE", help="the password is the "
                   "first line of FILE")  # fmt: skip


def cmd_vda5050(args: argparse.Namespace) -> int:
    from agvsumo.sumo.netedit import runnable
    from agvsumo.vda5050.bridge import BridgeConfig, serve
    from agvsumo.vda5050.broker import Security

    security = Security(args.ca, args.cert, args.key, args.username, args.password_env,
                        args.password_file, args.insecure)  # fmt: skip
    config = BridgeConfig(
        runnable(args.scenario), args.broker, args.manufacturer, args.interface, args.agvs,
        args.speed_factor, args.vda_version, args.out, args.duration, args.visualization,
        settings=tuple(args.set), seed=args.seed, actions=tuple(args.action),
        unknown_actions=args.unknown_actions, security=security,
        positions_every=args.positions_every,
    )  # fmt: skip
    topics = f"{args.interface}/v2/{args.manufacturer}/agv*"
    online = f"AGVs online at {topics} on {args.broker} (Ctrl-C stops)"
    result = serve(config, lambda n: print(f"vda5050: {n} {online}", flush=True))
    m = result.measures
    print(f"{result.status}: {m['simulated_s']:g} s simulated, orders received "
          f"{m['orders_received']:g}, finished {m['orders_finished']:g}, failed "
          f"{m['orders_failed']:g}, rejected {m['orders_rejected']:g}")  # fmt: skip
    if args.out is not None:
        print(f"wrote {args.out}")
    return 0 if result.status == "ok" else 3
