# A batch `tailor predict` as a Kubernetes Indexed Job: one pod per shard of the scans,
# JOB_COMPLETION_INDEX as I of `--shard I/N`; merge-job.yaml joins the patterns and summaries.
# UNTESTED HERE (see datagen-job.yaml): the Slurm scripts in scripts/slurm/ are the tested way.
#
#   kubectl apply -f predict-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/personaltailor-predict
#   kubectl apply -f merge-job.yaml   # with OUT=/data/patterns
#
# The scans are under /data/scans (a folder of .glb/.gltf, or give a manifest's path). A scan that
# cannot be read gets its row with the error; tailor then exits 1, which is taken as done here.
# Memory: 27 MB was the peak of a predict task with one thread, measured under Slurm.
apiVersion: batch/v1
kind: Job
metadata:
  name: personaltailor-predict
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: predict
          image: registry.example.com/personaltailor/tailor:latest
          env:
            - name: SHARDS
              value: "4"
            - name: RAYON_NUM_THREADS
              value: "1"
          command: ["sh", "-c"]
          args:
            - >-
              tailor predict /data/scans --out /data/patterns.shards/shard-$JOB_COMPLETION_INDEX
              --shard $JOB_COMPLETION_INDEX/$SHARDS --svg;
              status=$?; [ $status -eq 1 ] && exit 0; exit $status
          resources:
            requests: { cpu: "1", memory: 256Mi }
            limits: { memory: 256Mi }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: personaltailor-data
