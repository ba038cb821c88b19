"""Learning tools: fitting paper 1's interference model (:mod:`learning.interference`, ``mrta
fit-interference``), the bid env (:mod:`learning.bid_env`) and the learner's task-choice env
(:mod:`learning.task_env`), the ParallelEnv-to-VecEnv adapter (:mod:`learning.vec_env`),
parameter-shared PPO training (:mod:`learning.train`, ``mrta train``) and the ``learned`` policy
(:mod:`learning.learned`). See docs/learning.md."""
