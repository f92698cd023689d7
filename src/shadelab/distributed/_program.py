"""``python -m shadelab.distributed._program SPEC.json``: run one GL program
(the child process of :func:`shadelab.distributed.gl.run_limited`)."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(spec_path: str) -> int:
    spec = json.loads(Path(spec_path).read_text())
    result = Path(spec["result"])
    status = {"ok": False, "error": ""}
    if spec.get("memory_mb"):                # the cap on this process's address space
        import resource
        cap = int(spec["memory_mb"]) * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    try:
        from ..gl.run import ProgramError, run_program
        try:
            images = run_program(spec["program"], spec.get("args", ()),
                                 frames=int(spec.get("frames", 60)),
                                 size=tuple(spec["size"]) if spec.get("size") else None,
                                 events=spec.get("events"), dt=float(spec.get("dt", 1 / 60)),
                                 chdir=bool(spec.get("chdir", False)))
        except ProgramError as exc:
            status["error"] = str(exc)
            return 0
        if spec.get("out"):
            from ..cli.gl_run import write_frames
            status["files"] = [str(f) for f in write_frames(images, spec["out"])]
        else:
            import numpy as np
            arrays = {"n": np.int64(len(images))}
            for i, im in enumerate(images):
                arrays[f"c{i}"], arrays[f"d{i}"] = im.color, im.depth
            np.savez(result.with_suffix(".npz"), **arrays)
        status["ok"] = True
        return 0
    except MemoryError:
        status["error"] = "out of memory (MemoryError)"
        return 0
    except BaseException as exc:  # noqa: BLE001 - a program's exit or crash: reported
        status["error"] = f"{type(exc).__name__}: {exc}"
        return 0
    finally:
        result.with_suffix(".json").write_text(json.dumps(status))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
