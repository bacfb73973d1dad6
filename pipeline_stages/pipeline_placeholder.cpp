// replaced by the stage cores
