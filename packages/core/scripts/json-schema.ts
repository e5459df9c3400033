// Prints the JSON Schema of ExperimentConfig (draft 2020-12), for editors and other languages:
//   pnpm --filter @crowdanim/core --silent json-schema > experiment-config.schema.json
import { experimentConfigJsonSchema } from '../src/config/experiment.js';

console.log(JSON.stringify(experimentConfigJsonSchema(), null, 2));
