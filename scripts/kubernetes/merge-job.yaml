# Joins the shards of datagen-job.yaml or predict-job.yaml with `tailor merge`, once that job is
# complete (`kubectl wait --for=condition=complete job/...`): Kubernetes has no dependency between
# Jobs, so the waiting is yours. UNTESTED HERE (see datagen-job.yaml).
# Set OUT to the shards' output (/data/dataset or /data/patterns) and SHARDS to their number.
apiVersion: batch/v1
kind: Job
metadata:
  name: personaltailor-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/personaltailor/tailor:latest
          env:
            - { name: OUT, value: /data/dataset }
            - { name: SHARDS, value: "4" }
          command: ["sh", "-c"]
          args:
            - >-
              parts=""; i=0;
              while [ $i -lt $SHARDS ]; do parts="$parts $OUT.shards/shard-$i"; i=$((i+1)); done;
              exec tailor merge --out $OUT $parts
          resources:
            requests: { cpu: "1", memory: 256Mi }
            limits: { memory: 256Mi }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: personaltailor-data
