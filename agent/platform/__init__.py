"""Bodies the agent runs on: one interface (``agent.platform.base``), several implementations
(the simulator's body, the Nao V6's LoLA socket)."""
