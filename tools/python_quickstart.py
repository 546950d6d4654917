import dbugsim, matplotlib.pyplot as plt
summary, states = dbugsim.run(dbugsim.load_scenario("scenarios/paper.yaml"), "dbug0", seed=1)
print(summary["outcome"], summary["arrival_time_s"], summary["path_length_m"])
plt.plot(states["x_m"], states["y_m"]), plt.axis("equal"), plt.xlabel("x (m)"), plt.ylabel("y (m)")
plt.savefig("assets/python_quickstart.png", dpi=80)
