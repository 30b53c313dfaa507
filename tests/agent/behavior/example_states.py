"""States for the FSA semantics tests: each appends what it saw to ``fsa.log``."""


def idle(fsa):
    fsa.log.append(("idle", fsa.counter, fsa.firstFrame()))
    if fsa.want == "now":
        return fsa.goNow("walk")
    if fsa.want == "later":
        return fsa.goLater("walk")
    return fsa.stay()


def walk(fsa):
    fsa.log.append(("walk", fsa.counter, fsa.firstFrame()))
    if fsa.want == "loop":
        return fsa.goNow("walk_again")
    return fsa.stay()


def walk_again(fsa):
    return fsa.goNow("walk")


def broken(fsa):
    fsa.log.append(("broken", fsa.counter, fsa.firstFrame()))


def _helper(fsa):  # private: not a state
    return fsa.stay()
