# `tailor datagen` as a Kubernetes Indexed Job: one pod per shard, JOB_COMPLETION_INDEX as I of
# `--shard I/N`; the same dataset, merged, as one process makes (see merge-job.yaml).
# UNTESTED HERE: no Kubernetes runs on the machines this project is built on, so only the
# containers' commands were run, by hand, outside it; the Slurm scripts in scripts/slurm/ are the
# tested way. Written against the batch/v1 Job API (Kubernetes 1.24+).
#
#   kubectl apply -f datagen-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/personaltailor-datagen
#   kubectl apply -f merge-job.yaml
#
# Set before applying: the image (one with `tailor` on PATH: `cargo install --path tailor`; the
# trained weights are built into it), N in both `completions` and SHARDS, the datagen flags, and
# a ReadWriteMany volume claim that every pod mounts at /data. A failed pod is retried (an
# unfinished shard resumes where it stopped). Memory: 48 MB was the peak of a datagen task with
# one thread, measured under Slurm; 512Mi leaves room.
apiVersion: batch/v1
kind: Job
metadata:
  name: personaltailor-datagen
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: datagen
          image: registry.example.com/personaltailor/tailor:latest
          env:
            - name: SHARDS
              value: "4"
            # One garment at a time per CPU requested.
            - name: RAYON_NUM_THREADS
              value: "1"
          command: ["sh", "-c"]
          args:
            - >-
              exec tailor datagen --out /data/dataset.shards/shard-$JOB_COMPLETION_INDEX
              --shard $JOB_COMPLETION_INDEX/$SHARDS --quiet --per-type 500 --seed 1
          resources:
            requests: { cpu: "1", memory: 512Mi }
            limits: { memory: 512Mi }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: personaltailor-data
