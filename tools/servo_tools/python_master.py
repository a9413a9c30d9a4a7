"""The Python reference master over fmpy's FMU2Slave (`run_python`): libcosim's Jacobi call
sequence or a Gauss-Seidel coupling, optional input derivatives, components that are FMUs
or Python functions (`system.FunctionLoad`), a tqdm progress bar, captured FMU messages and
a clean end where an FMU stops the run. `servo_tools.cosim` re-exports `run_python`.
"""
from __future__ import annotations

import os

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .system import FunctionLoad, Result, check_names, variables


class _Slave:
    """One FMU under the Python master (fmpy's FMU2Slave). With ``messages`` (a list) its
    log messages are captured there as (status, category, text), and echoed to stdout as
    fmpy's default logger would print them when ``echo``."""

    def __init__(self, inst, path, messages=None, echo=True):
        md = read_model_description(os.fspath(path))
        self.inst = inst
        self.path = os.fspath(path)
        self.dir = extract(self.path)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=inst)
        self.vars = variables(path)
        self.can_interpolate = bool(md.coSimulation.canInterpolateInputs)
        self.max_output_order = int(md.coSimulation.maxOutputDerivativeOrder or 0)
        # the ctypes structure (and its logger) must outlive the instance: kept here
        self.callbacks = None if messages is None else _capturing_callbacks(messages, echo)

    def instantiate(self, start):
        self.fmu.instantiate(callbacks=self.callbacks)
        for name, value in start.items():
            self.set(name, value)

    def output_derivative(self, name):
        return self.fmu.getRealOutputDerivatives([self.vars[name].vr], [1])[0]

    def set_derivative(self, name, value):
        self.fmu.setRealInputDerivatives([self.vars[name].vr], [1], [value])

    def get(self, name):
        var = self.vars[name]
        return {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger,
                "Boolean": self.fmu.getBoolean}[var.type]([var.vr])[0]

    def set(self, name, value):
        var = self.vars[name]
        {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
         "Boolean": self.fmu.setBoolean}[var.type]([var.vr], [value])

    def free(self):
        try:
            self.fmu.freeInstance()
        except Exception:  # noqa: BLE001 - already freed or never instantiated
            pass


_STATUS = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")


def _capturing_callbacks(messages, echo):
    """fmi2CallbackFunctions whose logger appends (status, category, text) to messages.

    Without fmpy's native formatting proxy (fmpy.logging.addLoggerProxy): that proxy keeps
    one logger for the whole process, so installing it here would route every later FMU's
    messages, those of fmpy's default callbacks too, to this list. The message arrives as
    the printf format the FMU passed; the servo FMUs pass their text fully formatted with
    `%` written `%%` and `#` written `##` (FMI 2.0 2.1.5), which is undone here."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

    def logger(env, instance_name, status, category, message):
        text = message.decode("utf-8", "replace") if message else ""
        text = text.replace("%%", "%").replace("##", "#")
        cat = category.decode("utf-8", "replace") if category else ""
        messages.append((int(status), cat, text))
        if echo:
            name = instance_name.decode("utf-8", "replace") if instance_name else ""
            label = _STATUS[status] if 0 <= status < len(_STATUS) else str(status)
            print(f"[{label}] {name}: {text}", flush=True)

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return cb


class _FunctionSlave:
    """A `FunctionLoad` with the calls of `_Slave`: its inputs are stored when set, its
    output computed from them and its time when read."""

    can_interpolate = False
    max_output_order = 0

    def __init__(self, inst, load: FunctionLoad):
        self.inst, self.load = inst, load
        self.vars = load.variables
        self.t = 0.0
        self.inputs = {n: 0.0 for n in load.inputs}

    def instantiate(self, start):
        if start:
            raise KeyError(f"{self.inst} ({self.load!r}) has no parameters: {sorted(start)}")

    def set(self, name, value):
        self.inputs[name] = float(value)

    def get(self, name):
        if name != self.load.output:
            return self.inputs[name]
        f = float(self.load.f(self.t, self.inputs["x"], self.inputs["v"]))
        if not np.isfinite(f):
            raise FloatingPointError(f"{self.inst}: F_load({self.t}, {self.inputs['x']}, "
                                     f"{self.inputs['v']}) = {f}")
        return f

    # the FMU calls of the master: a function has no modes
    def setup(self, t0):
        self.t = t0

    def do_step(self, t, h):
        self.t = t + h

    def free(self):
        pass


def _progress_bar(progress, n, desc):
    """A tqdm bar over n steps (progress True), the caller's object (anything with
    update/close), or None."""
    if progress is None or progress is False:
        return None
    if progress is True:
        from tqdm import tqdm
        return tqdm(total=n, desc=desc, unit="step", unit_scale=True, mininterval=0.5,
                    leave=False)
    return progress


def run_python(fmus, connections, h, n, record, start_values=None, scheme="jacobi",
               order=None, derivatives=None, progress=None, messages=None, echo=True,
               on_stop="raise"):
    """The same system under a master written here over FMU2Slave.

    ``scheme="jacobi"`` repeats the call sequence of libcosim's fixed-step algorithm:
    initialization mode, one transfer of every connection, exit; then per step: DoStep on
    every component, read every connected output, write the connected inputs. ``Result``
    holds the recorded variables read before the transfer (libcosim's view) and, in
    ``post``, after it (ecos's view).

    ``scheme="gauss-seidel"``: per step, for each component in ``order`` (default: as
    listed), its connected inputs are set from the current outputs, then all components
    step. With the direct-feedthrough components first (the controller, the load) and the
    plant last, the plant applies u(t_k) computed from x(t_k): no lag.

    ``derivatives`` (Real connections into an FMU with ``canInterpolateInputs="true"``;
    after every transfer, first order):

    * ``None``: none (the inputs are held over the step);
    * ``"backward"``: (value now - value at the previous transfer)/h, the slope of the
      samples the master has - what ``fmpy.simulate_fmu(set_input_derivatives=True)`` sets
      from an input table, here from the loop's own past (0 at the first transfer);
    * ``"output"``: the source output's exact derivative (``fmi2GetRealOutputDerivatives``,
      where the source declares ``maxOutputDerivativeOrder`` >= 1), the way OMSimulator
      extrapolates inputs; connections whose source has none stay held.

    A component may be a `FunctionLoad` instead of an FMU path. ``progress``: True for a
    tqdm bar over the steps (or an object with ``update(n)``/``close()``). ``messages``: a
    list that collects every FMU log message as (status, category, text) (echoed to stdout
    when ``echo``; without a list fmpy's default logger prints them). ``on_stop``:
    ``"raise"`` lets an FMU's failed step raise (fmpy's FMICallException), ``"return"``
    ends the run there and returns what it has, with ``stopped_at`` and ``reason``.
    """
    if derivatives not in (None, "backward", "output"):
        raise ValueError(f"derivatives = {derivatives!r}: None, 'backward' or 'output'")
    if scheme not in ("jacobi", "gauss-seidel"):
        raise ValueError(f"scheme = {scheme!r}: 'jacobi' or 'gauss-seidel'")
    if on_stop not in ("raise", "return"):
        raise ValueError(f"on_stop = {on_stop!r}: 'raise' or 'return'")
    check_names(fmus, connections, record, start_values)
    if on_stop == "return" and messages is None:
        messages = []
    slaves = {}
    for inst, p in fmus.items():
        slaves[inst] = _FunctionSlave(inst, p) if isinstance(p, FunctionLoad) \
            else _Slave(inst, p, messages, echo)
    bar = None
    try:
        for inst, s in slaves.items():
            s.instantiate((start_values or {}).get(inst, {}))
            if isinstance(s, _FunctionSlave):
                s.setup(0.0)
            else:
                s.fmu.setupExperiment(startTime=0.0)
                s.fmu.enterInitializationMode()

        previous = {}
        initializing = [True]

        def rate(src, sv, dst, dv, value):
            """The derivative to hand to dst's input dv, or None (held)."""
            if derivatives is None or not slaves[dst].can_interpolate \
                    or slaves[dst].vars[dv].type != "Real":
                return None
            if derivatives == "output":
                # fmi2GetRealOutputDerivatives is not a call of initialization mode
                if slaves[src].max_output_order < 1 or initializing[0]:
                    return None
                return slaves[src].output_derivative(sv)
            key = (dst, dv)
            last = previous.get(key)
            previous[key] = value
            return 0.0 if last is None else (value - last) / h

        def deliver(conns, got):
            rates = [rate(*c, v) for c, v in zip(conns, got)]
            for (_, _, dst, dv), value in zip(conns, got):
                slaves[dst].set(dv, value)
            # after every fmi2SetReal: it ends the derivatives of its input
            for (_, _, dst, dv), d in zip(conns, rates):
                if d is not None:
                    slaves[dst].set_derivative(dv, d)

        def transfer_all():
            got = [slaves[src].get(sv) for src, sv, _, _ in connections]
            deliver(connections, got)

        def feed(dst_inst):
            conns = [c for c in connections if c[2] == dst_inst]
            deliver(conns, [slaves[src].get(sv) for src, sv, _, _ in conns])

        transfer_all()
        initializing[0] = False
        for s in slaves.values():
            if not isinstance(s, _FunctionSlave):
                s.fmu.exitInitializationMode()
        t = np.empty(n)
        pre = {key: np.empty(n) for key in record}
        post = {key: np.empty(n) for key in record}
        bar = _progress_bar(progress, n, f"{scheme} h = {h:g} s")
        stopped_at, reason = None, ""
        done = n
        for k in range(n):
            tk = k * h
            if scheme == "gauss-seidel":
                for inst in order or slaves:
                    feed(inst)
            logged = len(messages) if messages is not None else 0
            try:
                for s in slaves.values():
                    if isinstance(s, _FunctionSlave):
                        s.do_step(tk, h)
                    else:
                        s.fmu.doStep(tk, h)
            except Exception as e:  # noqa: BLE001 - fmpy raises FMICallException above Warning
                if on_stop == "raise":
                    raise
                stopped_at, done = tk, k
                new = [m for m in messages[logged:] if m[0] >= 1] if messages else []
                reason = "\n".join(text for _, _, text in new) or f"{type(e).__name__}: {e}"
                break
            t[k] = (k + 1) * h
            for key in record:
                pre[key][k] = slaves[key[0]].get(key[1])
            if scheme == "jacobi":
                transfer_all()
            for key in record:
                post[key][k] = slaves[key[0]].get(key[1])
            if bar is not None and (k + 1) % 100 == 0:
                bar.update(100)
        if stopped_at is None:
            for s in slaves.values():
                if not isinstance(s, _FunctionSlave):
                    s.fmu.terminate()
        cut = slice(0, done)
        return Result(t[cut], {key: v[cut] for key, v in pre.items()},
                      {key: v[cut] for key, v in post.items()}, stopped_at=stopped_at,
                      reason=reason, messages=messages if messages is not None else [])
    finally:
        if bar is not None:
            bar.close()
        for s in slaves.values():
            s.free()
