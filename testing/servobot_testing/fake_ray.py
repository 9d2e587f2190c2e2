"""A stand-in for the ray package, to test our use of Ray (tasks, results as they return, Ctrl-C,
a failed task, cancel) without Ray: install it with monkeypatch.setitem(sys.modules, 'ray',
FakeRay(...)).

Tasks run in this process, when get() asks for their result. wait() hands back the pending
tasks in `order` (submission indices; default: as submitted), one call per result.
interrupt_after=N: KeyboardInterrupt in wait() once N results were taken; fail=i: task i's get()
raises FakeRayError (as ray.exceptions.RayError); results_dir: at each get(), the stems of the
*.yaml files there are noted in files_at_get[i] (what was written before that result came).
"""
import types


class FakeRayError(Exception):
    """What a failed task raises (ray.exceptions.RayError)."""


class _Ref:
    def __init__(self, index, job, function):
        self.index, self.job, self.function = index, job, function


class FakeRay(types.ModuleType):

    def __init__(self, order=None, interrupt_after=None, fail=None, results_dir=None):
        super().__init__('ray')
        self.exceptions = types.SimpleNamespace(RayError=FakeRayError)
        self.order, self.interrupt_after, self.fail = order, interrupt_after, fail
        self.results_dir = results_dir
        self.address = None
        self.submitted, self.returned, self.cancelled = [], [], []
        self.waited = 0
        self.files_at_get = {}

    def init(self, address=None, **kwargs):
        self.address = address

    def remote(self, num_cpus=1, **kwargs):
        fake = self

        def wrap(function):
            class Task:
                @staticmethod
                def remote(job):
                    fake.submitted.append(job)
                    return _Ref(len(fake.submitted) - 1, job, function)
            return Task
        return wrap

    def wait(self, pending, num_returns=1, **kwargs):
        self.waited += 1
        if self.interrupt_after is not None and len(self.returned) >= self.interrupt_after:
            raise KeyboardInterrupt
        ranked = sorted(pending, key=self._rank)
        return ranked[:num_returns], [r for r in pending if r not in ranked[:num_returns]]

    def _rank(self, ref):
        return ref.index if self.order is None else self.order.index(ref.index)

    def get(self, refs, **kwargs):
        if isinstance(refs, list):
            return [self.get(ref) for ref in refs]
        if self.results_dir is not None:
            self.files_at_get[refs.index] = sorted(
                p.stem for p in self.results_dir.glob('*.yaml'))
        if refs.index == self.fail:
            raise FakeRayError(f'ray::_ray_job() (pid=1)\nValueError: run {refs.index} broke')
        self.returned.append(refs.index)
        return refs.function(refs.job)

    def cancel(self, ref, force=False, **kwargs):
        self.cancelled.append(ref.index)
