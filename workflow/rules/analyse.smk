# rules of the analyse stage (to be written)
